// SPDX-License-Identifier: Apache-2.0
// glint merge: the parts of a split render (crops x sample ranges, each a finished
// `glint render --checkpoint` state) into the image one render of the frame would have made.
#include "cli/args.h"
#include "cli/state_image.h"
#include "render/checkpoint.h"
#include "render/image_memory.h"
#include "render/merge_parts.h"

#include <glint/error.h>

#include <cstdio>
#include <filesystem>

namespace glint::cli {

int cmdMerge(const Args& a) {
    if (a.positional.empty()) throw UsageError{"merge needs the PARTS to merge"};
    if (a.output.empty()) throw UsageError{"merge needs -o OUT.exr"};
    if (std::filesystem::path(a.output).extension() != ".exr")
        throw UsageError{"merge writes an EXR: give -o OUT.exr, not '" + a.output + "'"};
    std::vector<NamedState> parts;
    for (const std::string& path : a.positional) parts.push_back({path, readState(path)});
    // The merged state, the frame and its image, before any of them is allocated.
    const RenderState& first = parts.front().state;
    ImageJob memoryJob;
    memoryJob.width = first.grid.width;
    memoryJob.height = first.grid.height;
    memoryJob.window = PixelWindow{0, 0, first.grid.width, first.grid.height};
    memoryJob.grid = first.grid;
    memoryJob.spp = memoryJob.sampleEnd = first.spp;
    memoryJob.checkpoint = !a.checkpoint.empty();
    checkImageMemory(memoryJob, 0, FileLoc{parts.front().name});
    const RenderState merged = mergeParts(parts);
    const Image image = assembleImage(merged.grid, merged.blocks, merged.window);
    writeStateImage(image,
                    {{"Software", "Glint " + merged.version},
                     {"glint:status", "merged from " + std::to_string(parts.size()) + " parts"},
                     {"glint:settings", merged.settings}},
                    a.output);
    if (!a.checkpoint.empty()) writeCheckpoint(merged, a.checkpoint);
    if (!a.quiet)
        std::fprintf(stderr, "glint: merged %zu parts into %s (%dx%d, %u spp)\n", parts.size(),
                     a.output.c_str(), image.width, image.height, merged.spp);
    return 0;
}

}  // namespace glint::cli
