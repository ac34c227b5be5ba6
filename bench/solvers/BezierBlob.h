// The prism section both solver benches use (solvers_bench's shape figures,
// curved_scene_bench's scene): a rounded square of four Bezier curves through
// (1, 0), (0, 1), (-1, 0), (0, -1), tangent to the unit circle's directions
// there (handles 0.55 long), so every wall is a true cubic.
#pragma once

#include "runtime/scene/Scene.h"

#include <vector>

inline std::vector<imagin::Curve2D> bezierBlob() {
  std::vector<imagin::Curve2D> blob;
  const double pts[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  for (int i = 0; i < 4; ++i) {
    imagin::Curve2D c{};
    c.kind = imagin::Curve2D::Kind::Bezier;
    const double *a = pts[i], *b = pts[(i + 1) % 4];
    c.x[0] = a[0], c.y[0] = a[1], c.x[3] = b[0], c.y[3] = b[1];
    c.x[1] = a[0] - 0.55 * a[1], c.y[1] = a[1] + 0.55 * a[0];
    c.x[2] = b[0] + 0.55 * b[1], c.y[2] = b[1] - 0.55 * b[0];
    blob.push_back(c);
  }
  return blob;
}
