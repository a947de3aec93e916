#!/bin/sh
# Writes what a launcher's skill registry takes of each skill named (skill_registry.hpp: its record,
# ezs::skill_info_v), under #ifdef EZS_BENCH_REGISTERED. A program that runs its skills builds their records with
# or without the checks, so the benchmark's second baseline (the "registered" columns) is the same file with the
# checks compiled out and the records built: what the checks cost such a program.
# Usage: registered.sh SKILL... >> file.cpp
set -eu
echo "#ifdef EZS_BENCH_REGISTERED"
printf "constexpr const ezs::skill_info* registered[] = {"
sep=
for s in "$@"; do
  printf "%s&ezs::skill_info_v<%s>" "$sep" "$s"
  sep=", "
done
echo "};"
echo "#endif"
