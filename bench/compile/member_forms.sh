#!/bin/sh
# Why the worst case of docs/benchmarks.md (hundreds of classes, each with a relation surface of thousands of
# members) is not made cheap by writing the members differently: the instructions g++ and clang++ execute
# (valgrind --tool=callgrind) for -fsyntax-only of C classes whose surfaces have P members each, in parts of 100
# as the generated header writes them, half data-property members and half object-property members, for three
# forms of the member:
#   generated       the generated header's form: a member template whose requires-clause names Self
#   non_template    data-property members as non-template members with a trailing requires-clause
#   unconstrained   no requires-clause at all (what declaring the members costs by itself)
# Usage: member_forms.sh [--compile-only] [P [C]]   (defaults 1000 members, 50 classes: about 5 minutes; needs
# valgrind). With --compile-only, each form is only compiled by both compilers (the smoke test, smoke.sh).
set -eu
only=
if [ "${1:-}" = --compile-only ]; then only=1; shift; fi
P=${1:-1000}
C=${2:-50}
[ -n "$only" ] || command -v valgrind > /dev/null ||
  { echo "member_forms.sh: needs valgrind (apt-get install valgrind)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
write() {  # write FORM > file.cpp
  form=$1
  cat <<'HEAD'
struct call_site {
  const char* file;
  unsigned line;
  constexpr call_site(const char* f = __builtin_FILE(), unsigned l = __builtin_LINE()) : file(f), line(l) {}
};
template <class C> struct subject;
template <class S> struct class_of;
template <class C> struct class_of<subject<C>> { using type = C; };
template <class P, class S> concept valid_data_subject = P::ok && class_of<S>::type::ok;
template <class P, class S, class O> concept valid_relation = P::ok && class_of<S>::type::ok && O::ok;
HEAD
  p=0
  while [ "$p" -lt "$P" ]; do echo "struct p$p { static constexpr bool ok = true; };"; p=$((p + 1)); done
  p=0
  while [ "$p" -lt "$P" ]; do
    if [ $((p % 100)) -eq 0 ]; then
      [ "$p" -gt 0 ] && echo "};"
      echo "template <class Self> struct part$((p / 100)) {"
    fi
    if [ $((p % 2)) -eq 0 ]; then
      case $form in
        generated) echo "  template <class S = Self> requires valid_data_subject<p$p, S> constexpr auto m$p(call_site at = {}) const { return static_cast<const S&>(*this).template data<p$p>(at); }" ;;
        non_template) echo "  constexpr auto m$p(call_site at = {}) const requires valid_data_subject<p$p, Self> { return static_cast<const Self&>(*this).template data<p$p>(at); }" ;;
        unconstrained) echo "  constexpr auto m$p(call_site at = {}) const { return static_cast<const Self&>(*this).template data<p$p>(at); }" ;;
      esac
    else
      case $form in
        generated) echo "  template <class O, class S = Self> requires valid_relation<p$p, S, O> constexpr auto m$p(const O& o, call_site at = {}) const { return static_cast<const S&>(*this).template rel<p$p>(o, at); }" ;;
        non_template) echo "  template <class O> requires valid_relation<p$p, Self, O> constexpr auto m$p(const O& o, call_site at = {}) const { return static_cast<const Self&>(*this).template rel<p$p>(o, at); }" ;;
        unconstrained) echo "  template <class O> constexpr auto m$p(const O& o, call_site at = {}) const { return static_cast<const Self&>(*this).template rel<p$p>(o, at); }" ;;
      esac
    fi
    p=$((p + 1))
  done
  echo "};"
  printf "template <class Self> struct surface"
  sep=" : "
  i=0
  while [ $((i * 100)) -lt "$P" ]; do printf "%spart%d<Self>" "$sep" "$i"; sep=", "; i=$((i + 1)); done
  echo " {};"
  cat <<'TAIL'
template <int I> struct cls { static constexpr bool ok = true; };
struct obj { static constexpr bool ok = true; };
template <class C> struct subject : surface<subject<C>> {
  template <class P> constexpr int data(call_site) const { return 1; }
  template <class P, class O> constexpr int rel(const O&, call_site) const { return 2; }
};
constexpr int use() {
  int s = 0;
TAIL
  c=0
  while [ "$c" -lt "$C" ]; do echo "  { subject<cls<$c>> x; s += x.m0() + x.m1(obj{}); }"; c=$((c + 1)); done
  echo "  return s;"
  echo "}"
  echo "static_assert(use() == $((3 * C)));"
}
count() {  # count CXX FILE: millions of instructions
  "$1" -std=c++20 -fsyntax-only "$2"  # a form that does not compile measures nothing
  [ -z "$only" ] || { echo compiles; return; }
  valgrind --tool=callgrind --callgrind-out-file=/dev/null --trace-children=yes "$1" -std=c++20 -fsyntax-only "$2" 2>&1 |
    awk '/Collected/ { s += $4 } END { printf "%.0f\n", s / 1e6 }'
}
if [ -n "$only" ]; then echo "$C classes x $P members: compiled only"; else echo "$C classes x $P members; instructions, millions"; fi
printf "%-14s %-8s %-8s\n" form g++ clang++
for form in generated non_template unconstrained; do
  write "$form" > "$work/$form.cpp"
  printf "%-14s %-8s %-8s\n" "$form" "$(count g++ "$work/$form.cpp")" "$(count clang++ "$work/$form.cpp")"
done
