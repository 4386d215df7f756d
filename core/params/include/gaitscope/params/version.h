#pragma once
/// @file version.h
namespace gaitscope::params {
inline constexpr const char* kVersion = "0.1.0";
} // namespace gaitscope::params
