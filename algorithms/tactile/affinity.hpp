#pragma once
// From a kernel similarity matrix to the edge weights of the similarity graph that spectral
// clustering cuts.
//
// The thesis uses the similarity itself (kRawKernel). On tactile images that graph has little
// contrast: K of two 2 x 8 x 8 images sums 8192 positive terms, most of them between cells that
// read about the same in both images (no contact), so images of different action phases differ
// by a few tens of percent and the normalized cut barely prefers the true phases. The default
// (kLocalScaling) measures instead the distance the kernel induces between images,
//   d^2(P, Q) = K(P, P) + K(Q, Q) - 2 K(P, Q)   (distance of the images' feature maps),
// and turns it into weights with the local scaling of self-tuning spectral clustering
// (Zelnik-Manor and Perona 2004):
//   W_ij = exp(-d_ij^2 / (sigma_i sigma_j)),  sigma_i = distance of image i to its n-th nearest
//   neighbour (n = 7), W_ii = 0,
// which is invariant to the intensity scale and adapts to phases of different spread.
#include <Eigen/Core>
#include <string>

namespace tactus {

enum class AffinityKind {
  kLocalScaling,  // kernel-induced distance with local scaling (default)
  kRawKernel,     // W = S, as in the thesis
};

struct AffinityOptions {
  AffinityKind kind = AffinityKind::kLocalScaling;
  int scale_neighbor = 7;  // sigma_i = distance to this nearest neighbour (clamped to n - 1)
};

// Parses "local-scaling" / "kernel"; throws std::invalid_argument listing the allowed names.
AffinityKind affinity_kind_from_name(const std::string& name);
std::string affinity_kind_name(AffinityKind kind);

// d_ij^2 = S_ii + S_jj - 2 S_ij, clamped at 0 against rounding.
Eigen::MatrixXd kernel_distance_squared(const Eigen::MatrixXd& similarity);

// The affinity matrix (symmetric, >= 0) of a symmetric similarity matrix.
Eigen::MatrixXd affinity_from_similarity(const Eigen::MatrixXd& similarity,
                                         const AffinityOptions& options = {});

}  // namespace tactus
