#include "dexplan/sdk/plugin.h"

#include <typeinfo>

#include <cxxabi.h>

DEXPLAN_SDK_NAMESPACE_BEGIN

namespace {
struct KindEntry {
  const char* kind;
  const char* interface_name;
};
constexpr KindEntry kKinds[] = {
    {"robot", "dexplan::Robot"},
    {"mechanics", "dexplan::Mechanics"},
    {"task", "dexplan::Task"},
    {"optimizer", "dexplan::Optimizer"},
};

std::string Demangle(const char* name) {
  int status = 0;
  char* demangled = abi::__cxa_demangle(name, nullptr, nullptr, &status);
  std::string s = status == 0 && demangled != nullptr ? demangled : name;
  std::free(demangled);
  return s;
}
}  // namespace

const std::vector<std::string>& PluginKinds() {
  static const std::vector<std::string> kinds = {"robot", "mechanics", "task", "optimizer"};
  return kinds;
}

std::string InterfaceNameOfKind(const std::string& kind) {
  for (const auto& k : kKinds) {
    if (kind == k.kind) return k.interface_name;
  }
  return "";
}

std::string KindOfInterface(const std::string& interface_name) {
  for (const auto& k : kKinds) {
    if (interface_name == k.interface_name) return k.kind;
  }
  return "";
}

bool IsValidPluginId(const std::string& id) {
  if (id.empty() || !(id[0] >= 'a' && id[0] <= 'z')) return false;
  for (char c : id) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

namespace internal {
void SetPluginIdentity(Plugin& plugin, const char* id) { plugin.id_ = id != nullptr ? id : ""; }
}  // namespace internal

Plugin::Plugin(const char* interface_name) : interface_name_(interface_name) {}
Plugin::~Plugin() = default;

std::string Plugin::Describe() const {
  const std::string kind = KindOfInterface(interface_name_);
  const std::string id = id_.empty() ? Demangle(typeid(*this).name()) : id_;
  return (kind.empty() ? std::string("plugin") : kind) + " '" + id + "'";
}

const ParameterSchema& Plugin::Schema() const {
  if (!schema_) {
    auto schema = std::make_unique<ParameterSchema>();
    Guarded("DoDeclareParameters", [&] { DoDeclareParameters(*schema); });
    schema_ = std::move(schema);
  }
  return *schema_;
}

void Plugin::Configure(const Config& config) {
  if (configured_) ContractViolation("Configure", "called twice; create a new plugin object instead");
  Config complete = Schema().Apply(config, Describe() + " config");
  Guarded("DoConfigure", [&] { DoConfigure(complete); });
  config_ = std::move(complete);
  configured_ = true;
}

void Plugin::DoDeclareParameters(ParameterSchema&) const {}
void Plugin::DoConfigure(const Config&) {}

void Plugin::RequireConfigured(const char* method) const {
  if (!configured_) ContractViolation(method, "called before Configure");
}

void Plugin::ContractViolation(const char* method, const std::string& what) const {
  throw ContractError(Describe() + ": " + method + ": " + what);
}

void Plugin::RethrowAsPluginError(const char* method) const {
  try {
    throw;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw PluginError(ErrorKind::kPluginFailure,
                      Describe() + " threw " + Demangle(typeid(e).name()) + " from " + method + ": " + e.what() +
                          ". Plugins must report failures as dexplan errors (dexplan::ConfigError, "
                          "dexplan::ContractError, ...); this is a bug in the plugin.");
  } catch (...) {
    throw PluginError(ErrorKind::kPluginFailure, Describe() + " threw a non-standard exception from " + method +
                                                     "; this is a bug in the plugin.");
  }
}

DEXPLAN_SDK_NAMESPACE_END
