# Sourced by the benchmark scripts: R runs of a command in scratch directory $work, printed as
# "MEDIAN_S PEAK_KB MIN_S MAX_S RUNS" (wall times; the peak memory of all runs). Every command runs R times, the
# long ones too: a compile of 20 s varies by seconds, and a row of one run once read a ratio well above what
# repeated runs of the same file gave, with nothing in the table to show it. A failing command stops the run: a compile that
# fails is never timed. t, mem and spread read the fields: `$(t "$x")` is the median, `$(spread "$x")` the
# median with its range, as the tables print it.
best() {
  : > "$work/times"
  for _ in $(seq "$R"); do
    if ! /usr/bin/time -o "$work/time" -f "%e %M" "$@" > /dev/null 2> "$work/err"; then
      echo "bench: this command failed, nothing measured: $*" >&2
      head -20 "$work/err" >&2
      return 1
    fi
    tail -1 "$work/time" >> "$work/times"
  done
  sort -n "$work/times" | awk '{ t[NR] = $1; if ($2 > m) m = $2 }
    END { printf "%s %s %s %s %d\n", t[int((NR + 1) / 2)], m, t[1], t[NR], NR }'
}
t() { echo "$1" | cut -d' ' -f1; }
mem() { echo "$1" | cut -d' ' -f2; }
spread() { echo "$1" | awk '{ if ($5 == 1) printf "%s (1 run)", $1; else printf "%s [%s-%s]", $1, $3, $4 }'; }
