#pragma once
/// @file version.h
namespace gaitscope {
inline constexpr const char* kVersion = "0.1.0";
} // namespace gaitscope
