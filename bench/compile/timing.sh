# Sourced by the benchmark scripts: best wall time (s) and peak memory (KB) of R runs of a command, in
# scratch directory $work. One run when a run takes over 20 s (the spread is then far below the differences
# measured); a failing command stops the run: a compile that fails is never timed.
best() {
  : > "$work/times"
  for _ in $(seq "$R"); do
    if ! /usr/bin/time -o "$work/time" -f "%e %M" "$@" > /dev/null 2> "$work/err"; then
      echo "bench: this command failed, nothing measured: $*" >&2
      head -20 "$work/err" >&2
      return 1
    fi
    tail -1 "$work/time" >> "$work/times"
    if [ "$(cut -d' ' -f1 < "$work/time" | cut -d. -f1)" -ge 20 ]; then break; fi
  done
  sort -n "$work/times" | head -1
}
