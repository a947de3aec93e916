// RDF graph isomorphism for the W3C evaluation tests: two graphs are the same when a bijection between their
// blank nodes maps one's triples onto the other's (RDF 1.1 Concepts 3.6). Blank nodes are first told apart
// by colour refinement (the colours of their neighbourhoods, iterated), then matched by backtracking among
// equal colours; the suites' graphs are small. Literals compare as RDF 1.1 does: a simple literal is an
// xsd:string, a language tag is case-insensitive.
#pragma once

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "ezskiros/ontology/rdf_graph.hpp"

namespace ezs_test {

namespace iso_detail {

using ezs::ontology::RdfGraph;
using ezs::ontology::Term;

inline std::string key(const Term& t) {
  if (t.is_iri()) return "<" + t.value + ">";
  if (t.is_blank()) return "_:";
  std::string lang = t.lang;
  std::transform(lang.begin(), lang.end(), lang.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::string dt = !lang.empty()        ? std::string(ezs::ontology::vocab::rdf) + "langString"
                         : t.datatype.empty() ? std::string(ezs::ontology::vocab::xsd) + "string"
                                              : t.datatype;
  return "\"" + t.value + "\"@" + lang + "^^<" + dt + ">";
}

struct Graph {
  std::set<std::tuple<std::string, std::string, std::string>> ground;  // triples without blank nodes
  std::vector<std::vector<std::string>> with_blanks;                   // s, p, o keys; a blank is "_:" + its id
  std::vector<std::string> blanks;
};

inline Graph normalise(const RdfGraph& g) {
  Graph out;
  std::set<std::vector<std::string>> seen;
  std::set<std::string> blanks;
  for (const auto& t : g.triples) {
    std::vector<std::string> k;
    bool blank = false;
    for (const Term* term : {&t.subject, &t.predicate, &t.object}) {
      if (term->is_blank()) {
        k.push_back("_:" + term->value);
        blanks.insert(term->value);
        blank = true;
      } else {
        k.push_back(key(*term));
      }
    }
    if (!blank)
      out.ground.insert({k[0], k[1], k[2]});
    else if (seen.insert(k).second)
      out.with_blanks.push_back(k);
  }
  out.blanks.assign(blanks.begin(), blanks.end());
  return out;
}

inline bool is_blank(const std::string& k) {
  return k.rfind("_:", 0) == 0 && k.size() > 2;
}

/// Colour refinement: a blank node's colour is its neighbourhood's multiset of (position, other terms'
/// keys or colours), iterated as often as there are blank nodes.
inline std::map<std::string, std::size_t> colours(const Graph& g) {
  std::map<std::string, std::size_t> colour;
  for (const auto& b : g.blanks) colour["_:" + b] = 0;
  for (std::size_t round = 0; round <= g.blanks.size(); ++round) {
    std::map<std::string, std::vector<std::string>> signature;
    for (const auto& t : g.with_blanks) {
      for (std::size_t pos = 0; pos < 3; ++pos) {
        if (!is_blank(t[pos])) continue;
        std::string s = std::to_string(pos);
        for (std::size_t other = 0; other < 3; ++other)
          s += "|" + (other == pos         ? std::string("*")
                      : is_blank(t[other]) ? std::to_string(colour[t[other]])
                                           : t[other]);
        signature[t[pos]].push_back(s);
      }
    }
    std::map<std::string, std::size_t> next;
    for (auto& [b, sig] : signature) {
      std::sort(sig.begin(), sig.end());
      std::string all;
      for (const auto& s : sig) all += s + "\n";
      next[b] = std::hash<std::string>{}(all);
    }
    if (next == colour) break;
    colour = std::move(next);
  }
  return colour;
}

}  // namespace iso_detail

/// Empty when `a` and `b` are isomorphic; otherwise what differs, for the test's message.
inline std::string graph_difference(const ezs::ontology::RdfGraph& a, const ezs::ontology::RdfGraph& b) {
  using namespace iso_detail;
  const Graph ga = normalise(a), gb = normalise(b);
  for (const auto& t : ga.ground)
    if (gb.ground.count(t) == 0)
      return "only in the result: " + std::get<0>(t) + " " + std::get<1>(t) + " " + std::get<2>(t);
  for (const auto& t : gb.ground)
    if (ga.ground.count(t) == 0) return "missing: " + std::get<0>(t) + " " + std::get<1>(t) + " " + std::get<2>(t);
  if (ga.with_blanks.size() != gb.with_blanks.size() || ga.blanks.size() != gb.blanks.size())
    return std::to_string(ga.with_blanks.size()) + " triples with blank nodes (" + std::to_string(ga.blanks.size()) +
           " nodes), expected " + std::to_string(gb.with_blanks.size()) + " (" + std::to_string(gb.blanks.size()) + ")";
  const auto ca = colours(ga), cb = colours(gb);
  std::set<std::vector<std::string>> target(gb.with_blanks.begin(), gb.with_blanks.end());
  std::vector<std::string> order;
  for (const auto& [blank, colour] : ca) order.push_back(blank);
  std::map<std::string, std::string> map;
  std::set<std::string> used;
  // Every triple of `a` whose blank nodes are all mapped must be in `b`.
  auto consistent = [&]() {
    for (const auto& t : ga.with_blanks) {
      std::vector<std::string> m = t;
      bool complete = true;
      for (auto& k : m) {
        if (!is_blank(k)) continue;
        const auto it = map.find(k);
        if (it == map.end())
          complete = false;
        else
          k = it->second;
      }
      if (complete && target.count(m) == 0) return false;
    }
    return true;
  };
  std::function<bool(std::size_t)> assign = [&](std::size_t i) {
    if (i == order.size()) return true;
    for (const auto& [candidate, colour] : cb) {
      if (colour != ca.at(order[i]) || used.count(candidate) != 0) continue;
      map[order[i]] = candidate;
      used.insert(candidate);
      if (consistent() && assign(i + 1)) return true;
      map.erase(order[i]);
      used.erase(candidate);
    }
    return false;
  };
  return assign(0) ? std::string() : "no mapping of the blank nodes makes the graphs equal";
}

}  // namespace ezs_test
