// SPDX-License-Identifier: Apache-2.0
/**
 * normals — example out-of-tree integrator: the first hit's shading normal as a colour.
 *
 * | parameter | type  | default | meaning                                       |
 * |-----------|-------|---------|-----------------------------------------------|
 * | scale     | float | 1       | multiplies the colour, >= 0                   |
 *
 * A camera ray that hits a surface returns scale * 0.5 * (ns + 1), so a normal facing +z is
 * (0.5, 0.5, 1) and one facing -z is (0.5, 0.5, 0); a ray that hits nothing returns the
 * background (not scaled). No lights, materials or secondary rays are used. A hit also fills the
 * AOVs (albedo = the returned colour, normal, depth), which is how the render loop tells hits
 * from misses for alpha; a miss leaves them alone.
 *
 * This plugin is built against an installed Glint with nothing but find_package(Glint); see
 * README.md next to it. It includes only the SDK header <glint/glint.h>.
 */
#include <glint/glint.h>

#include <algorithm>
#include <limits>
#include <memory>

namespace {

class Normals final : public glint::Integrator {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto n = std::make_unique<Normals>();
        n->scale_ = params.getFloat("scale");
        if (!(n->scale_ >= 0)) params.error("scale", "must be >= 0");
        return n.release();
    }

    glint::Colour radiance(const glint::Ray& ray, glint::TraceContext& ctx) const override {
        ++ctx.stats->camera;
        ctx.stats->maxDepth = std::max(ctx.stats->maxDepth, uint32_t(1));
        glint::SurfaceHit hit;
        if (!ctx.scene->intersect(ray, std::numeric_limits<float>::infinity(), &hit))
            return ctx.scene->background(ray);
        const glint::Vec3f& n = hit.ns;
        glint::Colour c =
            glint::Colour(0.5f * (n.x + 1), 0.5f * (n.y + 1), 0.5f * (n.z + 1)) * scale_;
        if (ctx.aov) {
            ctx.aov->albedo = c;
            ctx.aov->normal = n;
            ctx.aov->depth = hit.t * glint::length(ray.d);
        }
        return c;
    }

  private:
    float scale_ = 1;
};

constexpr glint::ParamSpec kParams[] = {
    {"scale", glint::ParamType::Float, "1", "multiplies the normal colour (>= 0)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Integrator, "normals", "example: first-hit shading normal as colour",
             kParams, Normals::create)
