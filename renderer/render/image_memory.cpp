// SPDX-License-Identifier: Apache-2.0
#include "render/image_memory.h"

#include "render/renderer.h"

#include <glint/error.h>
#include <glint/memory.h>

#include <algorithm>
#include <bit>
#include <climits>
#include <vector>

namespace glint {

namespace {

// The channels of Image (output.h): RGBA, albedo, normal, depth, spp.
constexpr uint64_t kImageChannels = 4 + 3 + 3 + 1 + 1;
// A block of a checkpoint before its sums: flags, done, the total's size, the node count and
// the statistics' count (render/checkpoint.cpp).
constexpr uint64_t kStateBlockHeader = 1 + 4 + 8 + 8 + 8;

/// Block columns (or rows) [first, last] that reach pixels [lo, hi) widened by the margin, and
/// the sum of their widths in the frame.
struct Span {
    uint64_t count = 0, pixels = 0;
};
Span spanOf(int lo, int hi, int margin, int side, int block) {
    const int from = std::max(0, lo - margin), to = std::min(side, hi + margin);
    Span s;
    if (from >= to) return s;
    const int first = from / block, last = (to - 1) / block;
    for (int b = first; b <= last; ++b) {
        const int width = std::min(block, side - b * block);
        s.pixels += uint64_t(width);
        ++s.count;
    }
    return s;
}

/// How many sample-tree nodes a block holds after samples [begin, end) (render/film_blocks.h's
/// pushLeaf: only a left child joins its right sibling).
uint64_t nodesOfRange(uint32_t begin, uint32_t end) {
    std::vector<std::pair<int, uint32_t>> nodes;
    for (uint32_t i = begin; i < end; ++i) {
        nodes.emplace_back(0, i);
        while (nodes.size() >= 2) {
            auto& left = nodes[nodes.size() - 2];
            const auto& right = nodes.back();
            if (left.first != right.first || left.second % 2 != 0 ||
                left.second + 1 != right.second)
                break;
            ++left.first;
            left.second /= 2;
            nodes.pop_back();
        }
    }
    return nodes.size();
}

std::string windowText(const PixelWindow& w) {
    return std::to_string(w.x0) + "," + std::to_string(w.y0) + "," + std::to_string(w.x1) + "," +
           std::to_string(w.y1);
}

}  // namespace

uint64_t ImageMemory::peak() const {
    const uint64_t held = addBytes(blocks, state);
    const uint64_t rendering = inFlight;
    const uint64_t assembling = addBytes(film, image);
    const uint64_t writing = addBytes(image, output);
    return addBytes(held, std::max({rendering, assembling, writing}));
}

ImageMemory estimateImageMemory(const ImageJob& job) {
    ImageMemory m;
    const BlockGrid& g = job.grid;
    const uint64_t m2 = 2 * uint64_t(g.margin);
    const uint64_t blocksX = (uint64_t(g.width) + uint64_t(g.block) - 1) / uint64_t(g.block);
    const uint64_t blocksY = (uint64_t(g.height) + uint64_t(g.block) - 1) / uint64_t(g.block);
    m.blockCount = blocksX * blocksY;
    m.blocks = bytesFor(m.blockCount, sizeof(BlockRecord));

    // The job's blocks' node floats, summed exactly: a block's node is kSplat floats per pixel
    // of the block widened by the margin and kOwn per pixel of its own, and the widths and
    // heights of a grid's columns and rows add up separately.
    const PixelWindow& w = job.window;
    const Span cols = spanOf(w.x0, w.x1, g.margin, g.width, g.block);
    const Span rows = spanOf(w.y0, w.y1, g.margin, g.height, g.block);
    const uint64_t splatPixels = (cols.pixels + cols.count * m2) * (rows.pixels + rows.count * m2);
    const uint64_t ownPixels = cols.pixels * rows.pixels;
    const uint64_t nodeBytes =
        bytesFor(addBytes(bytesFor(splatPixels, kSplat), bytesFor(ownPixels, kOwn)), sizeof(float));
    const bool wholeRange = job.sampleBegin == 0 && job.sampleEnd == job.spp;
    const uint64_t nodesHeld = wholeRange ? 1 : nodesOfRange(job.sampleBegin, job.sampleEnd);
    m.state = bytesFor(nodeBytes, nodesHeld);

    // A worker's block: its leaf and the nodes of its samples so far (as many as the bits of
    // the range), and adaptive sampling's statistics per pixel.
    const uint64_t bw = uint64_t(std::min(g.block, g.width)),
                   bh = uint64_t(std::min(g.block, g.height));
    const uint64_t oneNode = ((bw + m2) * (bh + m2) * kSplat + bw * bh * kOwn) * sizeof(float);
    const uint64_t perWorker =
        addBytes(bytesFor(oneNode, uint64_t(std::bit_width(job.sampleEnd - job.sampleBegin)) + 1),
                 job.adaptive ? bw * bh * sizeof(PixelWelford) : 0);
    const uint64_t workers = std::min(uint64_t(std::max(1, job.threads)), cols.count * rows.count);
    m.inFlight = bytesFor(perWorker, workers);

    const uint64_t framePixels = uint64_t(job.width) * uint64_t(job.height);
    const uint64_t windowPixels =
        uint64_t(std::max(0, w.width())) * uint64_t(std::max(0, w.height()));
    m.film = bytesFor(framePixels, (kSplat + kOwn) * sizeof(float));
    m.image = bytesFor(windowPixels, kImageChannels * sizeof(float));
    // An EXR of every channel, as floats and as the encoded file (zip may not shrink noise).
    uint64_t output = bytesFor(m.image, 2);
    if (job.checkpoint)
        output = std::max(output, addBytes(m.state, bytesFor(m.blockCount, kStateBlockHeader)));
    m.output = output;
    if (job.resumed) {
        m.blocks = bytesFor(m.blocks, 2);
        m.state = bytesFor(m.state, 2);
    }
    return m;
}

ImageJob imageJobFor(const RenderSettings& s, const std::optional<PixelWindow>& crop,
                     const std::optional<std::pair<uint32_t, uint32_t>>& samples, int threads) {
    RenderState frame;
    describeFrame(s, frame);
    ImageJob job;
    job.width = s.width;
    job.height = s.height;
    job.window = crop.value_or(PixelWindow{0, 0, s.width, s.height});
    job.grid = frame.grid;
    job.spp = frame.spp;
    job.sampleBegin = samples ? samples->first : 0;
    job.sampleEnd = samples ? samples->second : frame.spp;
    job.adaptive = frame.adaptive;
    job.threads = threads;
    return job;
}

int textureCacheMegabytes(const RenderSettings& s) {
    const uint64_t quarter = memoryBudget() / 4 >> 20;
    return int(std::clamp<uint64_t>(quarter, 1, uint64_t(s.textureCacheMb)));
}

void checkImageMemory(const ImageJob& job, uint64_t textureBytes, const FileLoc& loc) {
    const std::string frame = std::to_string(job.width) + "x" + std::to_string(job.height);
    const ImageMemory m = estimateImageMemory(job);
    // The render loop indexes blocks with int.
    if (m.blockCount > uint64_t(INT_MAX))
        throwError(loc, "a " + frame + " frame in blocks of " + std::to_string(job.grid.block) +
                            " pixels has " + std::to_string(m.blockCount) +
                            " blocks, more than Glint's limit of " + std::to_string(INT_MAX) +
                            "; raise \"tile_size\" or lower the resolution");
    const PixelWindow& w = job.window;
    std::string what = "a " + frame + " render";
    if (!(w == PixelWindow{0, 0, job.width, job.height})) what += " (crop " + windowText(w) + ")";
    what += "'s image buffers (film blocks " + formatBytes(addBytes(m.blocks, m.state)) +
            ", assembly " + formatBytes(addBytes(m.film, m.image)) + ", output " +
            formatBytes(m.output) + ") with the texture cache's " + formatBytes(textureBytes);
    const std::string refused = memoryBudgetExceeded(addBytes(m.peak(), textureBytes), what);
    if (!refused.empty()) throwError(loc, refused);
}

}  // namespace glint
