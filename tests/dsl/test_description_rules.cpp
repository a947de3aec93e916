// The whole-description rules on hand-made records, where the records a skill's description builds cannot reach:
// names that share a name_key without being equal, a name declared three times, conditions that differ only in
// kind, alternatives of an any_of. Each case runs at compile time (the rules as EZS_SKILL_CHECK runs them) and at
// run time (as the launch checks do), and the two must agree.
#include <doctest/doctest.h>

#include <ezskiros/dsl/description_rules.hpp>

#include <array>
#include <string_view>

namespace {

/// What the rules reported, in order: each finding as its rule and two indices.
struct finding {
  char rule = 0;  // 'd' duplicate name, 'u' unlinked inferred, 'c' contradiction, 'f' functional conflict
  int a = -1;
  int b = -1;
  friend constexpr bool operator==(const finding&, const finding&) = default;
};

struct recorder {
  std::array<finding, 16> found{};
  int count = 0;
  constexpr void add(char rule, int a, int b) {
    if (count < 16) found[static_cast<std::size_t>(count)] = {rule, a, b};
    ++count;
  }
  constexpr void duplicate_name(int p, int first) { add('d', p, first); }
  constexpr void unlinked_inferred(int p) { add('u', p, -1); }
  constexpr void contradiction(ezs::condition_set_id, int first, int second) { add('c', first, second); }
  constexpr void functional_conflict(ezs::condition_set_id, int first, int second) { add('f', first, second); }
  constexpr void generated_not_optional(int i) { add('g', i, -1); }
};

constexpr ezs::param_record param(std::string_view name, ezs::param_kind kind = ezs::param_kind::required) {
  ezs::param_record r = ezs::blank_param();
  r.name = name;
  r.kind = kind;
  return r;
}

// "Axe" and "Ate" have one name_key (size, first and last character) and differ; the many two-letter names fill
// the hash table's slots around them. "Gripper" is declared three times: each later one is reported with the first.
constexpr std::array<ezs::param_record, 12> kParams = {param("Gripper"), param("Axe"), param("Ate"),     param("A0"),
                                                       param("A1"),      param("A2"),  param("Gripper"), param("B0"),
                                                       param("B1"),      param("B2"),  param("Gripper"), param("Ate")};

constexpr recorder duplicates() {
  recorder r;
  const ezs::description_view d{kParams.data(), kParams.size(), {nullptr, nullptr, nullptr}, {0, 0, 0}};
  ezs::rules::duplicate_names(d, r);
  return r;
}

constexpr ezs::condition_record relation(int subject, int object, bool positive = true) {
  ezs::condition_record r = ezs::blank_condition();
  r.subject = subject;
  r.object = object;
  r.positive = positive;
  return r;
}

constexpr ezs::condition_record of_kind(ezs::condition_kind kind, int subject, bool positive = true) {
  ezs::condition_record r = ezs::blank_condition();
  r.kind = kind;
  r.subject = subject;
  r.positive = positive;
  return r;
}

// Pre-conditions: is_specified(B) and its negation contradict; the negation of is_specified(C) inside an any_of does
// not contradict is_specified(C), nor does a negated generate(B) of another kind; the negation outside does.
constexpr std::array<ezs::condition_record, 8> kPre = {of_kind(ezs::condition_kind::is_specified, 1),
                                                       of_kind(ezs::condition_kind::is_specified, 2),
                                                       of_kind(ezs::condition_kind::is_specified, 1, false),
                                                       [] {
                                                         ezs::condition_record head = ezs::blank_condition();
                                                         head.kind = ezs::condition_kind::any_of;
                                                         head.alternatives = 2;
                                                         return head;
                                                       }(),
                                                       of_kind(ezs::condition_kind::is_specified, 2, false),
                                                       relation(0, 1),
                                                       of_kind(ezs::condition_kind::generate, 1, false),
                                                       of_kind(ezs::condition_kind::is_specified, 2, false)};

constexpr std::array<ezs::param_record, 3> kThree = {param("A"), param("B"), param("C")};

constexpr recorder contradictions() {
  recorder r;
  const ezs::description_view d{kThree.data(), kThree.size(), {kPre.data(), nullptr, nullptr}, {kPre.size(), 0, 0}};
  ezs::rules::contradictions(d, r);
  return r;
}

// An inferred parameter linked by a relation, and one linked to nothing.
constexpr std::array<ezs::param_record, 3> kInferred = {param("Object"), param("Location", ezs::param_kind::inferred),
                                                        param("Pose", ezs::param_kind::inferred)};
constexpr std::array<ezs::condition_record, 1> kLink = {relation(1, 0)};

/// unlinked_inferred on parameters `params` with the pre-conditions `pre`.
template <std::size_t P, std::size_t C>
constexpr recorder unlinked_in(const std::array<ezs::param_record, P>& params,
                               const std::array<ezs::condition_record, C>& pre) {
  recorder r;
  const ezs::description_view d{params.data(), P, {pre.data(), nullptr, nullptr}, {C, 0, 0}};
  ezs::rules::unlinked_inferred(d, r);
  return r;
}

constexpr recorder unlinked() {
  return unlinked_in(kInferred, kLink);
}

// A chain written backwards, Robot to Location to Hand to Object: each pass over the pre-conditions anchors one
// more link, so a rule that made one pass would report Robot and Location. Pose is related only by a negation,
// Tool and Far only to each other.
constexpr auto inferred = ezs::param_kind::inferred;
constexpr std::array<ezs::param_record, 7> kChain = {
    param("Robot", inferred), param("Location", inferred), param("Object"),        param("Pose", inferred),
    param("Tool", inferred),  param("Far", inferred),      param("Hand", inferred)};
constexpr std::array<ezs::condition_record, 5> kChainPre = {relation(0, 1), relation(1, 6), relation(6, 2),
                                                            relation(3, 2, false), relation(4, 5)};

constexpr recorder chain() {
  return unlinked_in(kChain, kChainPre);
}

constexpr recorder kDuplicates = duplicates();
static_assert(kDuplicates.count == 3);
static_assert(kDuplicates.found[0] == finding{'d', 6, 0});
static_assert(kDuplicates.found[1] == finding{'d', 10, 0});
static_assert(kDuplicates.found[2] == finding{'d', 11, 2});

constexpr recorder kContradictions = contradictions();
static_assert(kContradictions.count == 2);
static_assert(kContradictions.found[0] == finding{'c', 0, 2});
static_assert(kContradictions.found[1] == finding{'c', 1, 7});

constexpr recorder kUnlinked = unlinked();
static_assert(kUnlinked.count == 1);
static_assert(kUnlinked.found[0] == finding{'u', 2, -1});

constexpr recorder kChainFound = chain();
static_assert(kChainFound.count == 3);
static_assert(kChainFound.found[0] == finding{'u', 3, -1});
static_assert(kChainFound.found[1] == finding{'u', 4, -1});
static_assert(kChainFound.found[2] == finding{'u', 5, -1});

}  // namespace

TEST_CASE("duplicate names: names sharing a key are told apart, each repeat is reported with the first") {
  const recorder r = duplicates();
  REQUIRE(r.count == 3);
  CHECK(r.found[0] == finding{'d', 6, 0});   // the second Gripper, with the first
  CHECK(r.found[1] == finding{'d', 10, 0});  // the third, with the first too
  CHECK(r.found[2] == finding{'d', 11, 2});  // the second Ate, not Axe (the same key)
}

TEST_CASE("contradictions: only the same kind about the same subject, never an any_of's alternative") {
  const recorder r = contradictions();
  REQUIRE(r.count == 2);
  CHECK(r.found[0] == finding{'c', 0, 2});
  CHECK(r.found[1] == finding{'c', 1, 7});
}

TEST_CASE("unlinked inferred: the linked one passes, the other is reported") {
  const recorder r = unlinked();
  REQUIRE(r.count == 1);
  CHECK(r.found[0] == finding{'u', 2, -1});
}

TEST_CASE("unlinked inferred: a chain written backwards is linked, a negation or a pair of inferred ones is not") {
  const recorder r = chain();
  REQUIRE(r.count == 3);
  CHECK(r.found[0] == finding{'u', 3, -1});  // Pose: only a negated relation
  CHECK(r.found[1] == finding{'u', 4, -1});  // Tool and Far: related only to each other
  CHECK(r.found[2] == finding{'u', 5, -1});
}
