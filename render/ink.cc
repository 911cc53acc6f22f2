#include "render/ink.h"

#include <algorithm>
#include <cmath>

namespace testbed::render {
namespace {

// Lateral tolerance of the first merge pass, as a fraction of the stroke width: small enough that
// merging cannot be seen at any sensible resolution.
constexpr double kInitialTolerance = 0.05;
// Beyond this the merge pass has effectively become "one segment per monotone connected run";
// more doubling cannot reduce the count further.
constexpr int kMaxMergePasses = 40;
constexpr double kHopelessTolerance = 1e4;

bool same_width(double a, double b) { return std::abs(a - b) <= 0.05 * std::max(a, b); }

// A run of merged segments grows from `origin` along the unit direction `dir` (zero until a
// segment of non-zero length has been seen).
struct Run {
  Eigen::Vector3d origin;
  Eigen::Vector3d dir;
  double reach = 0.0;  // furthest projection onto dir so far
};

Eigen::Vector3d unit_or_zero(const Eigen::Vector3d& v) {
  const double n = v.norm();
  return n > 1e-12 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::Zero();
}

// One greedy O(n) pass: appends a segment to the previous run when it starts where the run ends,
// has the same width, moves forward along the run (a stroke that doubles back must keep its
// return leg) and its end stays within tol_scale * width of the run's line. Every joint of a run
// was checked against that line when added, so the merged chord misses no ink by more than about
// twice the tolerance.
std::vector<InkSegment> merge_pass(std::span<const InkSegment> ink, double tol_scale) {
  std::vector<InkSegment> out;
  out.reserve(ink.size());
  Run run;
  for (const InkSegment& seg : ink) {
    if (!out.empty()) {
      InkSegment& last = out.back();
      const double width = std::min(last.width_m, seg.width_m);
      const bool joined = (last.to_W - seg.from_W).norm() <= 0.5 * width;
      if (joined && same_width(last.width_m, seg.width_m)) {
        if (run.dir.isZero()) {
          run.dir = unit_or_zero(seg.to_W - run.origin);
        }
        const Eigen::Vector3d rel = seg.to_W - run.origin;
        const double along = rel.dot(run.dir);
        const double lateral = (rel - along * run.dir).norm();
        if (along >= run.reach && lateral <= tol_scale * width) {
          last.to_W = seg.to_W;
          run.reach = along;
          continue;
        }
      }
    }
    out.push_back(seg);
    run.origin = seg.from_W;
    run.dir = unit_or_zero(seg.to_W - seg.from_W);
    run.reach = (seg.to_W - seg.from_W).dot(run.dir);
  }
  return out;
}

}  // namespace

std::vector<InkSegment> fit_ink_to_budget(std::span<const InkSegment> ink, std::size_t max_segments,
                                          InkStats* stats) {
  InkStats local;
  local.requested = ink.size();
  // Pass 0 (invisible tolerance) runs even when the ink fits; later passes only while it does not.
  std::vector<InkSegment> out = merge_pass(ink, kInitialTolerance);
  double tol = 2.0 * kInitialTolerance;
  for (int pass = 1; pass < kMaxMergePasses && out.size() > max_segments; ++pass, tol *= 2.0) {
    const std::size_t before = out.size();
    // Always merge from the original ink so that coarse passes do not compound earlier errors.
    out = merge_pass(ink, tol);
    // Once the tolerance dwarfs any desk, only pen lifts and reversals separate runs; stop.
    if (out.size() == before && tol > kHopelessTolerance) {
      break;
    }
  }
  local.merged = ink.size() - out.size();
  if (out.size() > max_segments) {
    local.dropped = out.size() - max_segments;
    out.erase(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(local.dropped));
  }
  local.drawn = out.size();
  if (stats != nullptr) {
    *stats = local;
  }
  return out;
}

void make_ink_geom(const InkSegment& segment, InkShape shape, mjvGeom* geom) {
  // MuJoCo 2.2's connector helper handles capsules and cylinders but not boxes. A cylinder's
  // frame (z along the segment, size = radius, radius, half-length) is exactly the frame of a box
  // with a square cross-section, so build that and relabel it.
  const int connector = shape == InkShape::kCapsule ? mjGEOM_CAPSULE : mjGEOM_CYLINDER;
  mjv_initGeom(geom, connector, nullptr, nullptr, nullptr, kInkRgba);
  // mjv_makeConnector takes the radius, i.e. half the stroke width.
  mjv_makeConnector(geom, connector, 0.5 * segment.width_m, segment.from_W.x(), segment.from_W.y(),
                    segment.from_W.z(), segment.to_W.x(), segment.to_W.y(), segment.to_W.z());
  if (shape == InkShape::kBox) {
    geom->type = mjGEOM_BOX;
  }
  geom->category = mjCAT_DECOR;
  geom->objtype = mjOBJ_UNKNOWN;
  geom->objid = -1;
  // Matte ink: no highlights, no reflections of the scene.
  geom->specular = 0.0f;
  geom->shininess = 0.0f;
  geom->reflectance = 0.0f;
  geom->emission = 0.0f;
}

}  // namespace testbed::render
