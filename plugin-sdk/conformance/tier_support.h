#pragma once
/// @file
/// What every conformance tier uses to register its tests and to judge what a plugin throws (defined in tiers.cc).

#include <functional>
#include <initializer_list>
#include <string>

#include "dexplan/sdk/errors.h"

namespace dexplan::conformance {

/// Registers the GoogleTest test suite.name running `body`.
void Register(const std::string& suite, const std::string& name, std::function<void()> body);

/// f must throw a dexplan error of one of `kinds`; a foreign exception, another kind or no exception is a failure
/// (reported with `what`).
void ExpectError(const std::function<void()>& f, std::initializer_list<ErrorKind> kinds, const std::string& what);

/// f must not throw; a dexplan error is reported with its message, anything else as an escape.
void ExpectNoError(const std::function<void()>& f, const std::string& what);

}  // namespace dexplan::conformance
