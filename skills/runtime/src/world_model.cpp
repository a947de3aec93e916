#include "ezskiros/runtime/world_model.hpp"

#include <algorithm>

namespace ezs::runtime {

namespace {
/// SkiROS2 ids end in -<n>: keep the next free number per class above any loaded one.
int id_number(const std::string& iri) {
  const auto dash = iri.rfind('-');
  if (dash == std::string::npos || dash + 1 == iri.size()) return -1;
  int n = 0;
  for (std::size_t i = dash + 1; i < iri.size(); ++i) {
    if (iri[i] < '0' || iri[i] > '9' || n > 100000000) return -1;
    n = n * 10 + (iri[i] - '0');
  }
  return n;
}
}  // namespace

void WorldModel::index(const Element& e) {
  by_class_[e.type].insert(e.id);
  for (const auto& t : e.other_types) by_class_[t].insert(e.id);
}
void WorldModel::unindex(const Element& e) {
  by_class_[e.type].erase(e.id);
  for (const auto& t : e.other_types) by_class_[t].erase(e.id);
}

const Element& WorldModel::add(Element e) {
  if (e.id.empty()) {
    // Ids are global in SkiROS2 (Product-3, Location-5): one counter for the whole model.
    int& next = next_index_[""];
    const auto [ns, local] = ontology::split_iri(e.type);
    do {
      e.id = ns + local + "-" + std::to_string(next++);
    } while (elements_.count(e.id) != 0);
  }
  next_index_[""] = std::max(next_index_[""], id_number(e.id) + 1);
  if (auto it = elements_.find(e.id); it != elements_.end()) {
    unindex(it->second);
    it->second = std::move(e);
    index(it->second);
    return it->second;
  }
  auto [it, inserted] = elements_.emplace(e.id, std::move(e));
  index(it->second);
  return it->second;
}

bool WorldModel::update(const Element& e) {
  auto it = elements_.find(e.id);
  if (it == elements_.end()) return false;
  unindex(it->second);
  it->second = e;
  index(it->second);
  return true;
}

bool WorldModel::remove(const std::string& id) {
  auto it = elements_.find(id);
  if (it == elements_.end()) return false;
  std::vector<Relation> gone;
  for (const auto& r : relations_)
    if (r.subject == id || r.object == id) gone.push_back(r);
  for (const auto& r : gone) unrelate(r.subject, r.property, r.object);
  unindex(it->second);
  elements_.erase(it);
  return true;
}

const Element* WorldModel::find(const std::string& id) const {
  auto it = elements_.find(id);
  return it == elements_.end() ? nullptr : &it->second;
}

bool WorldModel::is_a(const Element& e, const std::string& class_iri) const {
  if (ontology_->is_subclass(e.type, class_iri)) return true;
  return std::any_of(e.other_types.begin(), e.other_types.end(),
                     [&](const std::string& t) { return ontology_->is_subclass(t, class_iri); });
}

std::vector<const Element*> WorldModel::of_class(const std::string& class_iri) const {
  std::set<std::string> ids;
  for (const auto& [type, members] : by_class_)
    if (!members.empty() && ontology_->is_subclass(type, class_iri)) ids.insert(members.begin(), members.end());
  std::vector<const Element*> out;
  out.reserve(ids.size());
  for (const auto& id : ids) out.push_back(&elements_.at(id));
  return out;
}

const std::set<std::string>& WorldModel::sub_properties(const std::string& property) const {
  auto it = sub_properties_.find(property);
  if (it != sub_properties_.end()) return it->second;
  std::set<std::string> subs{property};
  for (const auto& [iri, p] : ontology_->properties)
    if (ontology_->is_subproperty(iri, property)) subs.insert(iri);
  return sub_properties_.emplace(property, std::move(subs)).first->second;
}

std::vector<const DataValue*> WorldModel::values(const Element& e, const std::string& property) const {
  const auto& subs = sub_properties(property);
  std::vector<const DataValue*> out;
  for (const auto& d : e.data)
    if (subs.count(d.property)) out.push_back(&d);
  return out;
}

bool WorldModel::set_value(const std::string& id, const std::string& property, Literal value) {
  auto it = elements_.find(id);
  if (it == elements_.end()) return false;
  auto& data = it->second.data;
  data.erase(std::remove_if(data.begin(), data.end(), [&](const DataValue& d) { return d.property == property; }),
             data.end());
  data.push_back({property, std::move(value), 0});
  return true;
}

bool WorldModel::relate(const std::string& subject, const std::string& property, const std::string& object, int line) {
  auto [it, inserted] = relations_.insert({subject, property, object, line});
  if (!inserted) return false;
  by_subject_.emplace(subject, &*it);
  by_object_.emplace(object, &*it);
  return true;
}

bool WorldModel::unrelate(const std::string& subject, const std::string& property, const std::string& object) {
  auto it = relations_.find({subject, property, object, 0});
  if (it == relations_.end()) return false;
  const Relation* r = &*it;
  for (auto* index : {&by_subject_, &by_object_}) {
    const std::string& key = index == &by_subject_ ? subject : object;
    auto [lo, hi] = index->equal_range(key);
    for (auto i = lo; i != hi; ++i)
      if (i->second == r) {
        index->erase(i);
        break;
      }
  }
  relations_.erase(it);
  return true;
}

bool WorldModel::holds(const std::string& subject, const std::string& property, const std::string& object) const {
  const auto& subs = sub_properties(property);
  auto [lo, hi] = by_subject_.equal_range(subject);
  for (auto i = lo; i != hi; ++i)
    if (i->second->object == object && subs.count(i->second->property)) return true;
  return false;
}

std::vector<std::string> WorldModel::objects(const std::string& subject, const std::string& property) const {
  const auto& subs = sub_properties(property);
  std::set<std::string> out;
  auto [lo, hi] = by_subject_.equal_range(subject);
  for (auto i = lo; i != hi; ++i)
    if (subs.count(i->second->property)) out.insert(i->second->object);
  return {out.begin(), out.end()};
}

std::vector<std::string> WorldModel::subjects(const std::string& property, const std::string& object) const {
  const auto& subs = sub_properties(property);
  std::set<std::string> out;
  auto [lo, hi] = by_object_.equal_range(object);
  for (auto i = lo; i != hi; ++i)
    if (subs.count(i->second->property)) out.insert(i->second->subject);
  return {out.begin(), out.end()};
}

std::vector<const Relation*> WorldModel::relations_of(const std::string& subject) const {
  std::vector<const Relation*> out;
  auto [lo, hi] = by_subject_.equal_range(subject);
  for (auto i = lo; i != hi; ++i) out.push_back(i->second);
  std::sort(out.begin(), out.end(), [](const Relation* a, const Relation* b) { return *a < *b; });
  return out;
}

std::string WorldModel::expand(const std::string& id) const {
  // The brackets first: `<http://...>` holds "://" too.
  if (id.size() > 2 && id.front() == '<' && id.back() == '>') return id.substr(1, id.size() - 2);
  if (id.find("://") != std::string::npos) return id;
  return ontology_->expand(id).value_or(std::string());
}

}  // namespace ezs::runtime
