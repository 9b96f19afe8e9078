// Exporting a node from a shared library (DESIGN.md §2).
//
//   PERSPECTA_PLUGIN(LeftRightJudge, "spatial.left_right", "1.0.0")
//
// expands to a plain-C descriptor exported under the Boost.DLL alias
// `perspecta_plugin`: the host reads and checks it (magic, SDK ABI, compiler and
// standard-library ABI) before it calls any C++ code of the library.
#pragma once

#include <cstdint>

#include <boost/dll/alias.hpp>

#include "perspecta/node.hpp"
#include "perspecta/version.hpp"

namespace perspecta {

constexpr std::uint32_t kDescriptorMagic = 0x50455253;   // "PERS"
constexpr std::uint32_t kDescriptorLayout = 1;

extern "C" {
struct PluginDescriptor {
  std::uint32_t magic;
  std::uint32_t layout;            // version of this struct's layout
  std::uint32_t sdk_abi;           // PERSPECTA_SDK_ABI_VERSION the plugin was built with
  const char* sdk_version;
  const char* kind;                // e.g. "spatial.left_right"
  const char* version;             // the plugin's own version
  const char* role;                // "node", "sensor", "head_pose", ...
  const char* compiler;            // e.g. "gcc 12.2.0"
  const char* stdlib_abi;          // e.g. "libstdc++ 20220819 cxx11-abi"
  const char* build_id;            // configure-time id of the build
  Node* (*create)();
  void (*destroy)(Node*);
};
}

}  // namespace perspecta

#define PERSPECTA_STRINGIFY_(x) #x
#define PERSPECTA_STRINGIFY(x) PERSPECTA_STRINGIFY_(x)

#if defined(__clang__)
#define PERSPECTA_COMPILER_ID "clang " __clang_version__
#elif defined(__GNUC__)
#define PERSPECTA_COMPILER_ID "gcc " PERSPECTA_STRINGIFY(__GNUC__) "." PERSPECTA_STRINGIFY(__GNUC_MINOR__)
#else
#define PERSPECTA_COMPILER_ID "unknown"
#endif

#if defined(__GLIBCXX__)
#define PERSPECTA_STDLIB_ID "libstdc++ cxx11-abi=" PERSPECTA_STRINGIFY(_GLIBCXX_USE_CXX11_ABI)
#elif defined(_LIBCPP_VERSION)
#define PERSPECTA_STDLIB_ID "libc++ " PERSPECTA_STRINGIFY(_LIBCPP_ABI_VERSION)
#else
#define PERSPECTA_STDLIB_ID "unknown"
#endif

// The build id: a plugin built with perspecta_add_plugin gets it from a generated source file
// (perspecta_plugin_build_id); one built otherwise may define PERSPECTA_BUILD_ID itself.
#ifndef PERSPECTA_BUILD_ID
extern "C" const char perspecta_plugin_build_id[];
#define PERSPECTA_BUILD_ID perspecta_plugin_build_id
#endif

// The SDK ABI a plugin claims; tests override it to build a deliberately mismatched plugin.
#ifndef PERSPECTA_PLUGIN_SDK_ABI
#define PERSPECTA_PLUGIN_SDK_ABI PERSPECTA_SDK_ABI_VERSION
#endif

#define PERSPECTA_PLUGIN(Class, Kind, Version)                                                         \
  namespace perspecta_plugin_detail {                                                                  \
  static ::perspecta::Node* create() { return new Class(); }                                           \
  static void destroy(::perspecta::Node* n) { delete n; }                                              \
  }                                                                                                    \
  extern "C" BOOST_SYMBOL_EXPORT const ::perspecta::PluginDescriptor perspecta_plugin_descriptor;      \
  const ::perspecta::PluginDescriptor perspecta_plugin_descriptor = {                                  \
      ::perspecta::kDescriptorMagic, ::perspecta::kDescriptorLayout, PERSPECTA_PLUGIN_SDK_ABI,          \
      PERSPECTA_SDK_VERSION,         Kind,                           Version,                          \
      Class::kRole,                  PERSPECTA_COMPILER_ID,          PERSPECTA_STDLIB_ID,              \
      PERSPECTA_BUILD_ID,            &perspecta_plugin_detail::create, &perspecta_plugin_detail::destroy}; \
  BOOST_DLL_ALIAS(perspecta_plugin_descriptor, perspecta_plugin)
