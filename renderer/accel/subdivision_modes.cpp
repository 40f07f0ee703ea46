// SPDX-License-Identifier: Apache-2.0
#include "accel/subdivision_modes.h"

#include <limits>

namespace glint::accel {

RTCSubdivisionMode embreeBoundary(SubdivisionCage::Boundary b) {
    switch (b) {
        case SubdivisionCage::Boundary::None:
            return RTC_SUBDIVISION_MODE_NO_BOUNDARY;
        case SubdivisionCage::Boundary::EdgeOnly:
            return RTC_SUBDIVISION_MODE_SMOOTH_BOUNDARY;
        case SubdivisionCage::Boundary::EdgeAndCorner:
            break;
    }
    return RTC_SUBDIVISION_MODE_PIN_CORNERS;
}

// OpenSubdiv's infinite sharpness (10 and more) is Embree's infinity: the two agree on every
// sharpness below it, and infinitely sharp features must stay sharp at any rate in both.
float embreeSharpness(float s) {
    return s >= SubdivisionCage::kInfiniteSharpness ? std::numeric_limits<float>::infinity() : s;
}

// The Embree subdivision mode that interpolates a face-varying channel as OpenSubdiv's
// face-varying linear interpolation does. None for CornersPlus1 and CornersPlus2, which also
// sharpen where three or more uv regions meet and which Embree does not have, and for None:
// Embree's SMOOTH_BOUNDARY, its nearest, puts face centres next to a seam some 1e-3 away from
// OpenSubdiv's limit uv (tests/unit/subdiv_uv_test.cpp measured it).
std::optional<RTCSubdivisionMode> embreeUvMode(SubdivisionCage::UvInterpolation mode) {
    using Uv = SubdivisionCage::UvInterpolation;
    switch (mode) {
        case Uv::CornersOnly:
            return RTC_SUBDIVISION_MODE_PIN_CORNERS;
        case Uv::None:
        case Uv::CornersPlus1:
        case Uv::CornersPlus2:
            return std::nullopt;
        case Uv::Boundaries:
            return RTC_SUBDIVISION_MODE_PIN_BOUNDARY;
        case Uv::All:
            return RTC_SUBDIVISION_MODE_PIN_ALL;
    }
    return std::nullopt;
}

}  // namespace glint::accel
