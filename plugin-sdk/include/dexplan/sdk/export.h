#pragma once
/// @file
/// Symbol visibility for the SDK. Plugins are built with hidden visibility, so every SDK class or function that a
/// plugin uses across the library boundary is marked DEXPLAN_SDK_API.

#define DEXPLAN_SDK_API __attribute__((visibility("default")))
