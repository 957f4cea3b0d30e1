#pragma once
// How the proxy distance gets its sign. A closed, manifold, consistently oriented mesh has an
// inside, and the closest feature's angle-weighted pseudonormal tells it exactly and cheaply
// (paper 3.3.4). Any other mesh (holes, seams, non-manifold edges, flipped patches) has no
// inside of its own; its sign comes from the generalized winding number, which closes holes
// along the surface where it crosses one half (field/fast_winding_number.h).

#include <string>

#include "mesh/mesh_validation.h"

namespace overcoat {

enum class SignMethod { Pseudonormal, WindingNumber };

struct SignChoice {
  SignMethod method = SignMethod::Pseudonormal;
  std::string reason;  // for the person: why this method
};

inline SignChoice chooseSignMethod(const MeshReport& report) {
  if (!report.manifold)
    return {SignMethod::WindingNumber, "the mesh has " + std::to_string(report.nonManifoldEdges) +
                                           " non-manifold edges: pseudonormals are not defined there"};
  if (!report.closed || report.boundaryEdges > 0)
    return {SignMethod::WindingNumber, "the mesh is open (" + std::to_string(report.boundaryEdges) +
                                           " boundary edges): its inside is where the winding number exceeds 1/2"};
  if (!report.oriented)
    return {SignMethod::WindingNumber, "the mesh is not consistently oriented (" +
                                           std::to_string(report.misorientedEdges) + " edges used twice the same way)"};
  return {SignMethod::Pseudonormal, "the mesh is closed, manifold and consistently oriented"};
}

inline const char* signMethodName(SignMethod m) {
  return m == SignMethod::Pseudonormal ? "pseudonormal" : "winding_number";
}

}  // namespace overcoat
