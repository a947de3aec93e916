#include "ezskiros/codegen/cpp_names.hpp"

#include <cctype>
#include <set>

namespace ezs::codegen {

using ontology::OntologyModel;
using ontology::split_iri;

namespace {
const std::set<std::string>& keywords() {
  static const std::set<std::string> k = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch", "char",
      "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr", "constinit",
      "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete", "do", "double",
      "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if",
      "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq", "nullptr", "operator", "or",
      "or_eq", "private", "protected", "public", "register", "reinterpret_cast", "requires", "return", "short",
      "signed", "sizeof", "static", "static_assert", "static_cast", "struct", "switch", "template", "this",
      "thread_local", "throw", "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using", "virtual",
      "void", "volatile", "wchar_t", "while", "xor", "xor_eq",
      // GNU mode's keyword, and identifiers with a special meaning in some contexts.
      "typeof", "final", "override", "import", "module"};
  return k;
}

/// Names that mean something else in a generated header, whatever scope the ontology name lands in:
/// macros that g++ and clang++ define in GNU mode or that the header's own includes define (a test derives
/// them from both compilers and checks this list covers them), the namespaces and members the generated
/// code and the DSL use (a property struct's traits, a parameter's members and bases).
const std::set<std::string>& reserved_names() {
  static const std::set<std::string> r = [] {
    std::set<std::string> s = {
        // Predefined in GNU mode, or defined by <cstdint>, <cstddef>, <string_view> and <cstdarg>.
        "linux", "unix", "i386", "offsetof", "va_arg", "va_copy", "va_end", "va_start", "NULL", "WEOF", "EOF", "assert",
        "errno", "stdin", "stdout", "stderr", "SIZE_MAX", "PTRDIFF_MIN", "PTRDIFF_MAX", "SIG_ATOMIC_MIN",
        "SIG_ATOMIC_MAX", "WCHAR_MIN", "WCHAR_MAX", "WINT_MIN", "WINT_MAX", "INTPTR_MIN", "INTPTR_MAX", "UINTPTR_MAX",
        "PTRDIFF_WIDTH", "SIG_ATOMIC_WIDTH", "SIZE_WIDTH", "WCHAR_WIDTH", "WINT_WIDTH", "INTPTR_WIDTH", "UINTPTR_WIDTH",
        "INTMAX_C", "INTMAX_MAX", "INTMAX_MIN", "INTMAX_WIDTH", "UINTMAX_C", "UINTMAX_MAX", "UINTMAX_WIDTH",
        // The namespaces every header names.
        "std", "ezs",
        // Members of the generated structs and of a parameter (ezs::param, ezs::subject, ezs::param_base).
        "iri", "curie", "domain", "range", "super", "inverse", "functional", "object_property", "data_property",
        "relations", "surface", "set", "subject", "param", "param_base"};
    // <cstdint>'s limit and constant macros, for every width.
    for (const char* w : {"8", "16", "32", "64"}) {
      const std::string n = w;
      for (const std::string& f : {"INT" + n + "_C", "INT" + n + "_MIN", "INT" + n + "_MAX", "INT" + n + "_WIDTH",
                                   "UINT" + n + "_C", "UINT" + n + "_MAX", "UINT" + n + "_WIDTH"})
        s.insert(f);
      for (const std::string kind : {"FAST", "LEAST"})
        for (const std::string& f :
             {"INT_" + kind + n + "_MIN", "INT_" + kind + n + "_MAX", "INT_" + kind + n + "_WIDTH",
              "UINT_" + kind + n + "_MAX", "UINT_" + kind + n + "_WIDTH"})
          s.insert(f);
    }
    return s;
  }();
  return r;
}

/// Names a namespace at global scope cannot take: `main`, and what the C library headers that every
/// generated header includes (<cstdint>, <string_view>, hence <cwchar>) declare in the global namespace.
const std::set<std::string>& global_names() {
  static const std::set<std::string> g = {"main",           "size_t",         "ptrdiff_t",
                                          "max_align_t",    "nullptr_t",      "wint_t",
                                          "wctype_t",       "mbstate_t",      "locale_t",
                                          "va_list",        "FILE",           "tm",
                                          "int8_t",         "int16_t",        "int32_t",
                                          "int64_t",        "uint8_t",        "uint16_t",
                                          "uint32_t",       "uint64_t",       "int_fast8_t",
                                          "int_fast16_t",   "int_fast32_t",   "int_fast64_t",
                                          "uint_fast8_t",   "uint_fast16_t",  "uint_fast32_t",
                                          "uint_fast64_t",  "int_least8_t",   "int_least16_t",
                                          "int_least32_t",  "int_least64_t",  "uint_least8_t",
                                          "uint_least16_t", "uint_least32_t", "uint_least64_t",
                                          "intmax_t",       "uintmax_t",      "intptr_t",
                                          "uintptr_t",      "rsize_t",        "btowc",
                                          "fgetwc",         "fgetws",         "fputwc",
                                          "fputws",         "fwide",          "fwprintf",
                                          "fwscanf",        "getwc",          "getwchar",
                                          "mbrlen",         "mbrtowc",        "mbsinit",
                                          "mbsnrtowcs",     "mbsrtowcs",      "open_wmemstream",
                                          "putwc",          "putwchar",       "swprintf",
                                          "swscanf",        "ungetwc",        "vfwprintf",
                                          "vfwscanf",       "vswprintf",      "vswscanf",
                                          "vwprintf",       "vwscanf",        "wcpcpy",
                                          "wcpncpy",        "wcrtomb",        "wcscasecmp",
                                          "wcscat",         "wcschr",         "wcschrnul",
                                          "wcscmp",         "wcscoll",        "wcscpy",
                                          "wcscspn",        "wcsdup",         "wcsftime",
                                          "wcslen",         "wcsncasecmp",    "wcsncat",
                                          "wcsncmp",        "wcsncpy",        "wcsnlen",
                                          "wcsnrtombs",     "wcspbrk",        "wcsrchr",
                                          "wcsrtombs",      "wcsspn",         "wcsstr",
                                          "wcstod",         "wcstof",         "wcstok",
                                          "wcstol",         "wcstold",        "wcstoll",
                                          "wcstoq",         "wcstoul",        "wcstoull",
                                          "wcstouq",        "wcswcs",         "wcswidth",
                                          "wcsxfrm",        "wctob",          "wcwidth",
                                          "wmemchr",        "wmemcmp",        "wmemcpy",
                                          "wmemmove",       "wmempcpy",       "wmemset",
                                          "wprintf",        "wscanf",         "swap"};
  return g;
}

/// Why `id` cannot be used as it is, or "" when it can.
std::string reserved_because(const std::string& id, bool global_scope) {
  if (keywords().count(id)) return "a C++ keyword";
  if (id.rfind("ezs_", 0) == 0) return "ezs_ names are the generated code's own";
  if (id.rfind("report_", 0) == 0) return "a member of every parameter";
  if (reserved_names().count(id)) return "a name the generated header or its includes already use";
  if (global_scope && global_names().count(id)) return "a name the C and C++ libraries declare globally";
  if (global_scope && id.rfind("_", 0) == 0) return "reserved at global scope";
  return {};
}

std::string make_identifier(const std::string& raw, bool global_scope) {
  std::string out;
  for (unsigned char c : raw) out += (std::isalnum(c) != 0 || c == '_') ? static_cast<char>(c) : '_';
  if (out.empty()) out = "_unnamed";
  // Reserved: a double underscore anywhere, or an underscore then a capital at the start.
  for (std::size_t pos; (pos = out.find("__")) != std::string::npos;) out.erase(pos, 1);
  if (std::isdigit(static_cast<unsigned char>(out[0])) != 0) out = "_" + out;
  if (out.size() > 1 && out[0] == '_' && std::isupper(static_cast<unsigned char>(out[1])) != 0) out = "x" + out;
  if (global_scope && out[0] == '_') out = "x" + out;
  // Appending '_' can make a prefix the generated code owns ("ezs" -> "ezs_"): those get a leading 'x'.
  while (!reserved_because(out, global_scope).empty())
    out = out.rfind("ezs_", 0) == 0 || out.rfind("report_", 0) == 0 ? "x" + out : out + "_";
  return out;
}
}  // namespace

std::string cpp_identifier(const std::string& raw) {
  return make_identifier(raw, false);
}
std::string cpp_namespace_name(const std::string& raw) {
  return make_identifier(raw, true);
}

std::string renaming_reason(const std::string& raw, const std::string& id, bool global_scope) {
  if (id == raw) return {};
  const std::string why = reserved_because(raw, global_scope);
  return why.empty() ? "not a valid C++ identifier" : why;
}

CppNames assign_cpp_names(const OntologyModel& model) {
  CppNames names;
  // Classes first, so that a property sharing its name with a class in the same namespace is the one renamed.
  std::map<std::string, std::set<std::string>> used;  // namespace -> identifiers taken
  std::set<std::string> reported_namespaces;
  auto place = [&](std::map<std::string, CppName>& into, const std::string& iri, const char* what,
                   const std::string& clash_suffix) {
    auto [ns_iri, local] = split_iri(iri);
    const auto p = model.prefixes.find(ns_iri);
    const std::string prefix = p != model.prefixes.end() ? p->second : "ns";
    const std::string ns = cpp_namespace_name(prefix);
    if (ns != prefix && reported_namespaces.insert(prefix).second)
      names.renamings.push_back("prefix " + prefix + " is namespace " + ns + " (" + renaming_reason(prefix, ns, true) +
                                ")");
    std::string id = cpp_identifier(local);
    std::string why = renaming_reason(local, id, false);
    if (used[ns].count(id)) {
      std::string base = id + clash_suffix;
      std::string candidate = base;
      for (int n = 2; used[ns].count(candidate); ++n) candidate = base + std::to_string(n);
      why = std::string("clashes with another name in namespace ") + ns;
      id = candidate;
    }
    used[ns].insert(id);
    if (!why.empty())
      names.renamings.push_back(std::string(what) + " " + prefix + ":" + local + " is " + ns + "::" + id + " (" + why +
                                ")");
    into[iri] = {ns, id};
  };
  for (const auto& [iri, c] : model.classes) place(names.classes, iri, "class", "_class");
  for (const auto& [iri, p] : model.properties) place(names.properties, iri, "property", "_property");

  // Members on parameters (`Object.hasA(...)`) share one scope across all namespaces. A renamed member
  // (ns_name) may itself be taken: count up until it is unique.
  std::map<std::string, std::string> member_owner;
  for (const auto& [iri, p] : model.properties) {
    const CppName& n = names.properties[iri];
    std::string member = n.name;
    if (member_owner.count(member)) {
      const std::string base = n.ns + "_" + n.name;
      member = base;
      for (int k = 2; member_owner.count(member); ++k) member = base + std::to_string(k);
      names.renamings.push_back("property " + model.curie(iri) + " is the member ." + member + "() (." + n.name +
                                "() is " + model.curie(member_owner[n.name]) + ")");
    }
    member_owner[member] = iri;
    names.members[iri] = member;
  }
  return names;
}

}  // namespace ezs::codegen
