# SPDX-License-Identifier: Apache-2.0
"""A frame cut into jobs: tiles x sample ranges."""
from farm_common import FarmError


# The film's block (16 pixels square for the Gaussian filter at its usual widths, tile_size for
# the box filter, 16 by default): a crop renders every block that reaches its window, so tiles
# that end inside a block render it twice. Right, but slower.
BLOCK = 16


def cuts(n, parts, align=1):
    """`parts` + 1 boundaries splitting [0, n) into nearly equal pieces, on multiples of
    `align` where every piece is at least that long."""
    plain = [i * n // parts for i in range(parts + 1)]
    if n // parts < align:
        return plain
    aligned = [min(n, round(i * n / parts / align) * align) for i in range(parts)] + [n]
    return aligned if all(a < b for a, b in zip(aligned, aligned[1:])) else plain


def make_jobs(a, width, height, spp):
    if a.columns > width or a.rows > height:
        raise FarmError(f"--tiles {a.tiles} has more tiles than the frame's {width}x{height} "
                        "pixels")
    if a.samples_per_job:
        edges = list(range(0, spp, a.samples_per_job)) + [spp]
    else:
        k = a.sample_chunks or 1
        if k > spp:
            raise FarmError(f"--sample-chunks {k} is more than the frame's {spp} spp")
        edges = cuts(spp, k)
    xs, ys = cuts(width, a.columns, BLOCK), cuts(height, a.rows, BLOCK)
    jobs = []
    for row in range(a.rows):
        for col in range(a.columns):
            for s0, s1 in zip(edges, edges[1:]):
                crop = (xs[col], ys[row], xs[col + 1], ys[row + 1])
                jobs.append({
                    "name": f"tile{col}-{row}_s{s0}-{s1}",
                    "crop": crop,
                    "samples": (s0, s1),
                    # What the progress bar counts: pixels x samples.
                    "weight": (crop[2] - crop[0]) * (crop[3] - crop[1]) * (s1 - s0),
                })
    return jobs
