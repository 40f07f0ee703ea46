// SPDX-License-Identifier: Apache-2.0
// POV-Ray 3.7 scene files (.pov). The parser lives in scene/pov/; this is its entry point.
#include "scene/importer.h"
#include "scene/pov/parser.h"

namespace glint {

void importPovScene(const std::string& path, SceneBuilder& builder) {
    pov::Options options;
    options.includePaths = builder.overrides().includePaths;
    options.strict = builder.overrides().strict;
    options.limits = builder.overrides().povLimits;
    options.allowExternalFiles = builder.overrides().allowExternalFiles;
    if (builder.overrides().width) options.imageWidth = *builder.overrides().width;
    if (builder.overrides().height) options.imageHeight = *builder.overrides().height;
    pov::Parser(path, builder, std::move(options)).run();
}

}  // namespace glint
