#include <hydronet/network/registry.hpp>

#include <cmath>
#include <stdexcept>

namespace hydronet {

void ComponentContext::error(const std::string& param, const std::string& message) {
  failed_ = true;
  const std::string ptr = param.empty() ? where_.pointer : params_.at(param).pointer;
  diags_.error(where_.file, ptr, where_.component, message);
}

bool ComponentContext::check_derived(const std::string& quantity, double value,
                                     const std::vector<std::string>& from, bool nonzero) {
  const bool ok = std::isfinite(value) && (nonzero ? std::isnormal(value) : usable_real(value));
  if (ok) return true;
  std::vector<std::string> shown;
  for (const auto& name : from) shown.push_back(params_.show(name));
  error(from.empty() ? std::string() : from.front(),
        quantity + " = " + format_number(value) + " from " + join(shown) + " is not a finite" +
            (nonzero ? ", non-zero" : "") +
            " number: the parameters are out of the range the model can compute with");
  return false;
}

TypeDecl::TypeDecl(std::string name, std::string summary, std::string equations) {
  type_.name = std::move(name);
  type_.summary = std::move(summary);
  type_.equations = std::move(equations);
}

TypeDecl& TypeDecl::port(std::string name, Domain domain, std::string doc) {
  type_.ports.push_back({std::move(name), domain, std::move(doc)});
  return *this;
}

ComponentType TypeDecl::done(ComponentFactory create) {
  ComponentType t = type_;
  t.params = params_.specs();
  t.create = std::move(create);
  return t;
}

void Registry::add(ComponentType type) {
  const std::string key = type.name;
  if (!types_.emplace(key, std::move(type)).second)
    throw std::logic_error("hydronet: component type '" + key + "' registered twice");
}

const ComponentType* Registry::find(const std::string& name) const {
  auto it = types_.find(name);
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<std::string> Registry::names() const {
  std::vector<std::string> out;
  for (const auto& kv : types_) out.push_back(kv.first);
  return out;
}

}  // namespace hydronet
