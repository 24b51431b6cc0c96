#pragma once
// Normalized spectral clustering after Shi and Malik (2000), as the thesis applies it to tactile
// images (section 3.3.2): with affinity W and degrees D = diag(W 1), the first k generalized
// eigenvectors of L u = lambda D u (L = D - W) embed every image as a row of U (n x k), and k-means
// on those rows gives the clusters.
//
// The generalized problem is solved through the symmetric normalized Laplacian
// L_sym = I - D^-1/2 W D^-1/2: if L_sym v = lambda v then u = D^-1/2 v solves L u = lambda D u.
// An image with zero degree (no similarity to any other) has no defined D^-1/2; it gets the zero
// row in U and joins whichever cluster's centre is nearest the origin.
#include <Eigen/Core>
#include <vector>

#include "algorithms/common/rng.hpp"
#include "algorithms/tactile/kmeans.hpp"

namespace tactus {

struct SpectralEmbedding {
  Eigen::MatrixXd u;            // n x k: generalized eigenvectors as columns (u^T D u = 1)
  Eigen::VectorXd eigenvalues;  // k smallest lambda of L u = lambda D u, ascending, in [0, 2]
};

// Each eigenvector's sign is fixed (entry of largest magnitude positive) so that the same
// affinity gives the same embedding. Throws std::invalid_argument unless 1 <= k <= n and W is
// square, finite, symmetric and non-negative.
SpectralEmbedding shi_malik_embedding(const Eigen::MatrixXd& affinity, int k);

struct SpectralClustering {
  std::vector<int> labels;  // per image, numbered by first appearance (image 0 has label 0)
  SpectralEmbedding embedding;
  double inertia = 0.0;     // k-means objective on the rows of u
};

SpectralClustering shi_malik_clustering(const Eigen::MatrixXd& affinity, int k, Rng& rng,
                                        const KMeansOptions& kmeans_options = {});

}  // namespace tactus
