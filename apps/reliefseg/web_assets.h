#pragma once

// The workbench page's files, bundled from web/ at build time (cmake/embed_web.cmake writes
// web_assets.cpp).

#include <cstddef>
#include <span>

namespace reliefseg::cli {

struct WebAsset {
  const char* path;  ///< as requested: "/", "/app.js", ...
  const char* content_type;
  const unsigned char* data;
  std::size_t size;
};

std::span<const WebAsset> web_assets();

}  // namespace reliefseg::cli
