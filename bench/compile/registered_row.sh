# One row of the checks' cost (sourced by dsl_overhead.sh and fixed_points.sh, after timing.sh): a file compiled
# -fsyntax-only with the checks and with EZS_NO_CHECKS, as written and with EZS_BENCH_REGISTERED (the skills'
# records built, as a program that runs them builds them: registered.sh), the median of R runs each, the four
# in turn (side_by_side).
# checked/baseline is the checks' cost over the skills declared only; reg_checked/reg_baseline over a program
# that has their records anyway.
registered_header() {
  printf "%-22s %-8s %-22s %-22s %-7s %-22s %-22s %-7s %-8s\n" case compiler checked_s baseline_s ratio \
    reg_checked_s reg_baseline_s ratio peak_MB
}
registered_row() {  # registered_row CASE CXX FILE FLAGS...
  name=$1 cxx=$2 file=$3
  shift 3
  r=$(side_by_side ";-DEZS_NO_CHECKS;-DEZS_BENCH_REGISTERED;-DEZS_NO_CHECKS -DEZS_BENCH_REGISTERED" \
    "$cxx" -std=c++20 -fsyntax-only "$@" "$file")
  c=$(nth "$r" 1)
  b=$(nth "$r" 2)
  rc=$(nth "$r" 3)
  rb=$(nth "$r" 4)
  printf "%-22s %-8s %-22s %-22s %-7s %-22s %-22s %-7s %-8s\n" "$name" "$cxx" "$(spread "$c")" "$(spread "$b")" \
    "$(echo "scale=2; $(t "$c") / $(t "$b")" | bc)" "$(spread "$rc")" "$(spread "$rb")" \
    "$(echo "scale=2; $(t "$rc") / $(t "$rb")" | bc)" "$(($(mem "$c") / 1024))"
}
