#include "tier_support.h"

#include <iomanip>
#include <sstream>
#include <typeinfo>

#include <gtest/gtest.h>

#include "isolation.h"

namespace dexplan::conformance {

namespace {

class FunctionTest : public testing::Test {
 public:
  explicit FunctionTest(std::function<void()> body) : body_(std::move(body)) {}
  void TestBody() override { RunCheck(body_); }

 private:
  std::function<void()> body_;
};

struct CheckedConfigHolder {
  Config config;
  std::string description = "defaults";
};
CheckedConfigHolder& Checked() {
  static CheckedConfigHolder holder;
  return holder;
}

std::string KindList(std::initializer_list<ErrorKind> kinds) {
  std::string s;
  for (ErrorKind k : kinds) s += (s.empty() ? "" : " or ") + std::string(ErrorKindName(k));
  return s;
}

}  // namespace

void Register(const std::string& suite, const std::string& name, std::function<void()> body) {
  testing::RegisterTest(suite.c_str(), name.c_str(), nullptr, nullptr, __FILE__, __LINE__,
                        [body]() -> testing::Test* { return new FunctionTest(body); });
}

void SetCheckedConfig(Config config, std::string description) {
  Checked().config = std::move(config);
  Checked().description = std::move(description);
}
const Config& CheckedConfig() { return Checked().config; }
const std::string& CheckedConfigDescription() { return Checked().description; }

bool RunGuarded(const std::function<void()>& f, const std::string& what,
                const std::function<void(const Error&)>& on_error) {
  try {
    f();
    return true;
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::kPluginFailure) {
      ADD_FAILURE() << what << ": a non-dexplan exception escaped the plugin: " << e.what();
    } else {
      on_error(e);
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": a non-dexplan exception escaped: " << typeid(e).name() << ": " << e.what();
  } catch (...) {
    ADD_FAILURE() << what << ": a non-standard exception escaped";
  }
  return false;
}

void ExpectError(const std::function<void()>& f, std::initializer_list<ErrorKind> kinds, const std::string& what) {
  const bool returned = RunGuarded(f, what, [&](const Error& e) {
    for (ErrorKind k : kinds) {
      if (e.kind() == k) return;
    }
    ADD_FAILURE() << what << ": expected a " << KindList(kinds) << ", got a " << ErrorKindName(e.kind()) << ": "
                  << e.what();
  });
  if (returned) ADD_FAILURE() << what << ": expected a " << KindList(kinds) << ", but nothing was thrown";
}

void ExpectNoError(const std::function<void()>& f, const std::string& what) {
  RunGuarded(f, what, [&](const Error& e) {
    ADD_FAILURE() << what << " failed: " << ErrorKindName(e.kind()) << ": " << e.what();
  });
}

std::string Fmt(double v) {
  std::ostringstream s;
  s << std::setprecision(9) << v;
  return s.str();
}

std::string Fmt(const Eigen::VectorXd& v) {
  std::ostringstream s;
  s << std::setprecision(17) << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  return s.str() + "]";
}

std::string Fmt(const Vector3& v, int digits) {
  std::ostringstream s;
  s << std::setprecision(digits) << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

std::string PoseText(const Pose& pose) {
  const Vector7 v = pose.ToVector();
  std::ostringstream s;
  s << std::setprecision(9) << "[";
  for (int i = 0; i < 7; ++i) s << (i ? ", " : "") << v[i];
  return s.str() + "]";
}

std::string Exact(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

std::string Exact(const std::vector<double>& values) {
  const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  return Fmt(v);
}

std::string Exact(const Vector3& v) { return Fmt(v, 17); }

std::string Exact(const std::vector<Vector3>& points) {
  std::string s = "[";
  for (std::size_t i = 0; i < points.size(); ++i) s += (i ? ", " : "") + Exact(points[i]);
  return s + "]";
}

std::string Exact(const Pose& pose) { return Fmt(Eigen::VectorXd(pose.ToVector())); }

std::string Exact(const ContactPoint& contact) {
  return Exact(contact.position) + " n " + Exact(contact.normal) + " d " + Exact(contact.signed_distance);
}

std::string Exact(const RobotContacts& contacts) {
  std::string s = "[";
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    s += (i ? ", " : "") + (contacts.fingers[i] ? Exact(*contacts.fingers[i]) : std::string("-"));
  }
  return s + "]";
}

Failures::~Failures() {
  if (count_ > kMaxReported) {
    ADD_FAILURE() << check_ << ": " << (count_ - kMaxReported) << " more failures like the above (" << count_
                  << " in all)";
  }
}

void Failures::Add(const std::string& message) {
  if (++count_ <= kMaxReported) ADD_FAILURE() << check_ << ": " << message;
}

}  // namespace dexplan::conformance
