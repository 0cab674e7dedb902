// Output - the viewer's page template (viewer/: three.js and the page code, bundled by esbuild at build
// time) as built into this binary: the page's text before and after its JSON data.
//
// Embedded rather than installed next to the binary: the page must work from the build tree, an
// installed tree and a copied binary alike, and ~0.6 MB of text costs nothing to carry.
#pragma once

#include <optional>
#include <string_view>

namespace flightsim {

struct ViewerBundle {
  std::string_view before_data;  ///< up to the opening of the data <script> element
  std::string_view after_data;   ///< from its closing tag to the end of the page
};

/// The bundle, or nullopt when the binary was built with -DFLIGHTSIM_VIEWER=OFF.
std::optional<ViewerBundle> viewer_bundle();

/// What to tell a user who asks for a page from a binary without the viewer.
inline constexpr std::string_view kNoViewerMessage =
    "this flightsim was built without the 3-D viewer (-DFLIGHTSIM_VIEWER=OFF); rebuild with "
    "-DFLIGHTSIM_VIEWER=ON (needs nodejs and npm: bash .ci/install-deps)";

}  // namespace flightsim
