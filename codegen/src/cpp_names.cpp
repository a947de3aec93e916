#include "ezskiros/codegen/cpp_names.hpp"

#include <cctype>
#include <set>

namespace ezs::codegen {

namespace {
const std::set<std::string>& keywords() {
  static const std::set<std::string> k = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch",
      "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr",
      "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default",
      "delete", "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false",
      "float", "for", "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new",
      "noexcept", "not", "not_eq", "nullptr", "operator", "or", "or_eq", "private", "protected", "public",
      "register", "reinterpret_cast", "requires", "return", "short", "signed", "sizeof", "static",
      "static_assert", "static_cast", "struct", "switch", "template", "this", "thread_local", "throw", "true",
      "try", "typedef", "typeid", "typename", "union", "unsigned", "using", "virtual", "void", "volatile",
      "wchar_t", "while", "xor", "xor_eq",
      // Names the generated code itself uses in the same scopes.
      "std", "ezs", "final", "override", "import", "module"};
  return k;
}
}  // namespace

std::string cpp_identifier(const std::string& raw) {
  std::string out;
  for (unsigned char c : raw) out += (std::isalnum(c) != 0 || c == '_') ? static_cast<char>(c) : '_';
  if (out.empty()) out = "_unnamed";
  // Reserved: a double underscore anywhere, or an underscore then a capital at the start.
  for (std::size_t pos; (pos = out.find("__")) != std::string::npos;) out.erase(pos, 1);
  if (std::isdigit(static_cast<unsigned char>(out[0])) != 0) out = "_" + out;
  if (out.size() > 1 && out[0] == '_' && std::isupper(static_cast<unsigned char>(out[1])) != 0) out = "x" + out;
  if (keywords().count(out)) out += "_";
  return out;
}

CppNames assign_cpp_names(const OntologyModel& model) {
  CppNames names;
  // Classes first, so that a property sharing its name with a class in the same namespace is the one renamed.
  std::map<std::string, std::set<std::string>> used;  // namespace -> identifiers taken
  auto place = [&](std::map<std::string, CppName>& into, const std::string& iri, const char* what,
                   const std::string& clash_suffix) {
    auto [ns_iri, local] = split_iri(iri);
    const auto p = model.prefixes.find(ns_iri);
    const std::string prefix = p != model.prefixes.end() ? p->second : "ns";
    const std::string ns = cpp_identifier(prefix);
    std::string id = cpp_identifier(local);
    std::string why = id != local ? (keywords().count(local) ? "a C++ keyword" : "not a valid C++ identifier") : "";
    if (used[ns].count(id)) {
      std::string base = id + clash_suffix;
      std::string candidate = base;
      for (int n = 2; used[ns].count(candidate); ++n) candidate = base + std::to_string(n);
      why = std::string("clashes with another name in namespace ") + ns;
      id = candidate;
    }
    used[ns].insert(id);
    if (!why.empty())
      names.renamings.push_back(std::string(what) + " " + prefix + ":" + local + " is " + ns + "::" + id + " (" +
                                why + ")");
    into[iri] = {ns, id};
  };
  for (const auto& [iri, c] : model.classes)
    place(names.classes, iri, "class", "_class");
  for (const auto& [iri, p] : model.properties) place(names.properties, iri, "property", "_property");

  // Members on parameters (`Object.hasA(...)`) share one scope across all namespaces.
  std::map<std::string, std::string> member_owner;
  for (const auto& [iri, p] : model.properties) {
    const CppName& n = names.properties[iri];
    std::string member = n.name;
    if (member_owner.count(member)) {
      member = n.ns + "_" + n.name;
      names.renamings.push_back("property " + model.curie(iri) + " is the member ." + member + "() (." + n.name +
                                "() is " + model.curie(member_owner[n.name]) + ")");
    }
    member_owner[member] = iri;
    names.members[iri] = member;
  }
  return names;
}

}  // namespace ezs::codegen
