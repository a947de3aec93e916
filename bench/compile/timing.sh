# Sourced by the benchmark scripts: R runs of a command in scratch directory $work, printed as
# "MEDIAN_S PEAK_KB MIN_S MAX_S RUNS" (wall times; the peak memory of all runs). Every command runs R times, the
# long ones too: a compile of 20 s varies by seconds, and a row of one run once read a ratio well above what
# repeated runs of the same file gave, with nothing in the table to show it. A failing command stops the run: a
# compile that fails is never timed. t, mem and spread read the fields: `$(t "$x")` is the median, `$(spread "$x")`
# the median with its range, as the tables print it.

# One timed run of a command, its "SECONDS PEAK_KB" appended to file $1.
timed_run() {
  _timed_into=$1
  shift
  if ! /usr/bin/time -o "$work/time" -f "%e %M" "$@" > /dev/null 2> "$work/err"; then
    echo "bench: this command failed, nothing measured: $*" >&2
    head -20 "$work/err" >&2
    return 1
  fi
  tail -1 "$work/time" >> "$_timed_into"
}
# The runs in file $1 as one result line.
summary() {
  sort -n "$1" | awk '{ t[NR] = $1; if ($2 > m) m = $2 }
    END { printf "%s %s %s %s %d\n", t[int((NR + 1) / 2)], m, t[1], t[NR], NR }'
}
best() {
  : > "$work/times"
  for _ in $(seq "$R"); do timed_run "$work/times" "$@" || return 1; done
  summary "$work/times"
}
# side_by_side "FLAGS;FLAGS;..." COMMAND...: the command with each variant's flags appended (words, split at
# spaces; a variant may be empty), R rounds of one run of each variant in turn; one result line per variant, in
# order (`$(nth "$r" 2)` is the second). The two sides of a ratio alternate, so that a slow spell of the machine
# falls on both: one spell over three consecutive runs of one side once read 1.56 for a ratio of about 1.02.
side_by_side() {  # shell functions share their callers' variables: these are prefixed
  _sbs_variants=$1
  shift
  _sbs_n=$(echo "$_sbs_variants" | awk -F';' '{ print NF }')
  for _sbs_i in $(seq "$_sbs_n"); do : > "$work/times.$_sbs_i"; done
  for _ in $(seq "$R"); do
    for _sbs_i in $(seq "$_sbs_n"); do
      _sbs_flags=$(echo "$_sbs_variants" | cut -d';' -f"$_sbs_i")
      # shellcheck disable=SC2086  # the flags are words
      timed_run "$work/times.$_sbs_i" "$@" $_sbs_flags || return 1
    done
  done
  for _sbs_i in $(seq "$_sbs_n"); do summary "$work/times.$_sbs_i"; done
}
nth() { echo "$1" | sed -n "$2p"; }
t() { echo "$1" | cut -d' ' -f1; }
mem() { echo "$1" | cut -d' ' -f2; }
spread() { echo "$1" | awk '{ if ($5 == 1) printf "%s (1 run)", $1; else printf "%s [%s-%s]", $1, $3, $4 }'; }
