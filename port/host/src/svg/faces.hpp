// The obstacles' surface as the 3D view sees it: the voxel faces turned to
// the camera that no neighbour covers, with the outline only where a planar
// region ends, and the culling of faces that later faces paint over.
#pragma once

#include <cstddef>
#include <vector>

#include "camera.hpp"
#include "window.hpp"

namespace mpso_host::svg {

// A face on screen, in tenths of a pixel: the file's resolution, so that
// relative moves add up to exactly the corners an absolute path would have.
struct Face {
  long key;
  int axis;
  long x[4], y[4];
  unsigned outline;  // bit k: draw edge k, from corner k to corner k + 1
};

std::size_t count_faces(const Voxels& v, const Camera& cam, std::size_t stop_above);
std::vector<Face> exposed_faces(const Voxels& v, const Camera& cam);
void cull_hidden(std::vector<Face>& faces);

}  // namespace mpso_host::svg
