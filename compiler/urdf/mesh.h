// A URDF's meshes as weldc reads them: found (`package://` against the package folders), STL
// files read (binary or ASCII), and the capsules that contain every vertex of one, said against
// the mesh's convex hull (Qhull).
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "weldc/runtime/geometry.h"

namespace weldc {

// Where a mesh's file name points: `package://PACKAGE/PATH` in the first of `package_paths` that
// holds PACKAGE/PATH (or that is PACKAGE itself), `file://PATH` and a plain path as they stand,
// a relative one in `relative_to`. Empty where none is; `tried` gets where it looked.
std::string find_mesh(const std::string& filename, const std::vector<std::string>& package_paths,
                      const std::filesystem::path& relative_to, std::vector<std::string>& tried);

// The triangles of an STL file, in its own units; or nothing, with why in `error` ("line 12:
// 'vertex' needs three finite numbers", "a binary STL of 1200 triangles is 60084 bytes, the file
// 5000").
using Triangle = std::array<Vec3, 3>;
struct StlMesh {
  std::vector<Triangle> triangles;
};
std::optional<StlMesh> read_stl(const std::string& path, std::string* error);
// The same of an STL file's bytes.
std::optional<StlMesh> parse_stl(const std::string& bytes, std::string* error);
// The largest STL file read_stl reads: a binary one of some five million triangles.
inline constexpr std::uintmax_t kMaxStlBytes = 256u << 20;

// The distinct corners of `triangles`, in a fixed order.
std::vector<Vec3> distinct_vertices(const std::vector<Triangle>& triangles);

// A capsule that contains every one of `points` (at least one): its axis along the one of the
// points' three principal directions that gives the least volume, its ends and radius the least
// that hold them all.
Capsule bounding_capsule(const std::vector<Vec3>& points);

// At most `most` capsules whose union contains the whole of `triangles` (and so the solid they
// bound): the triangles cut in two by a plane across a principal direction where two capsules
// hold the halves in less volume (each half with the triangles clipped at the plane, so that
// nothing between the halves' vertices is lost), as long as a cut saves a tenth of the whole.
// A link's mesh is seldom one cylinder: an upper arm and its motor take two.
std::vector<Capsule> bounding_capsules(const std::vector<Triangle>& triangles, int most);

double capsule_volume(const Capsule& c);

// The volume of the points' convex hull (mm^3 where they are in mm), or nothing where they
// span no volume (fewer than four, or all on a plane).
std::optional<double> convex_hull_volume(const std::vector<Vec3>& points);

}  // namespace weldc
