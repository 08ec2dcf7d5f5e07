// Mesh edge preprocessing for the geometric line methods: which edges of a triangle mesh
// are borders, creases, material boundaries, non-manifold or winding flips.
//
// In: a scene::TriangleMesh (positions + indices; material_id per triangle). Out: one
// MeshEdge per undirected edge that has at least one usable face. Vertices at equal
// positions are welded first (STL and split-normal exports duplicate them), so an edge is a
// pair of positions, not of indices.
// Rules (Gooch/Markosian conventions, cosines only, never acos):
//  - Degenerate faces (area below `min_area`, or non-finite) are left out of every test:
//    they neither make a border nor a crease and cannot give a NaN normal.
//  - border: exactly one usable face.
//  - crease: two usable faces whose face normals satisfy N1.N2 < cos(crease_deg); an edge
//    with three or more usable faces, or whose two faces traverse it in the same direction
//    (inconsistent winding: their normals cannot be compared), counts as sharp = crease.
//  - material: the usable faces do not all carry the same material id.
// Why not OpenMesh's halfedge mesh: it cannot hold the non-manifold faces these rules
// must see (it drops them on import); the census runs on the indexed triangles instead.
#pragma once

#include <inkwell/gbuffer/status.h>
#include <inkwell/scene/mesh.h>

#include <cstdint>
#include <vector>

namespace inkwell::toon {

enum EdgeFlag : std::uint8_t {
  kEdgeBorder = 1,
  kEdgeCrease = 2,
  kEdgeMaterial = 4,
  kEdgeNonManifold = 8,  ///< three or more usable faces (also a crease)
  kEdgeFlipped = 16,     ///< two faces with inconsistent winding (also a crease)
};

struct MeshEdge {
  std::uint32_t v0 = 0, v1 = 0;  ///< welded vertex indices (into MeshEdges::positions), v0 < v1
  std::int32_t face0 = -1, face1 = -1;  ///< first two usable faces (triangle indices), -1 = none
  std::uint8_t flags = 0;        ///< EdgeFlag bits
  float cos_dihedral = 1;        ///< N1.N2 of face0 and face1 (1 when there are not two faces)
};

struct MeshEdges {
  std::vector<float> positions;          ///< welded positions, xyz per vertex
  std::vector<float> face_normals;       ///< xyz per triangle ((0,0,0) for degenerate faces)
  std::vector<std::uint8_t> usable;      ///< per triangle: 1 if it takes part in the tests
  std::vector<MeshEdge> edges;           ///< sorted by (v0, v1)
  size_t degenerate_faces = 0;
  size_t count(EdgeFlag f) const;        ///< edges with flag f
};

struct EdgeParams {
  float crease_deg = 60.f;   // angle between face normals above which an edge is a crease, degrees; (0, 180)
  double min_area = 1e-12;   // faces with area below this (scene units^2) are degenerate; >= 0
  bool weld = true;          // join vertices at bit-identical positions before the census
};
Status validate(const EdgeParams& p);

/// The edge census of `mesh`. Errors: bad params (Usage), indices out of range (Input).
/// Cost: O(T log T) for T triangles (a sort of 3T directed edges).
Status classify_edges(const scene::TriangleMesh& mesh, MeshEdges& out, const EdgeParams& p = {});

}  // namespace inkwell::toon
