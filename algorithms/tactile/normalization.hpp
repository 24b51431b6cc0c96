#pragma once
// Normalization of tactile series before they are compared (thesis section 3.4 and 4.3.1).
// Frames are the columns of a cells x n matrix, as in TactileSeries::frames.
#include <Eigen/Core>

namespace tactus {

// Mean and standard deviation of every cell over a series (population form, 1/n), so that a
// standardized cell has mean 0 and standard deviation exactly 1.
struct CellStatistics {
  Eigen::VectorXd mean;  // per cell, in the frames' unit
  Eigen::VectorXd std;   // per cell, >= 0
};

CellStatistics cell_statistics(const Eigen::MatrixXd& frames);

// Per cell: subtract its mean over the series and divide by its standard deviation. A cell whose
// deviation is below `min_std` (default 1e-9, far below any sensor's resolution in kPa) never
// changed during the series: it carries no information about the action, and dividing its
// rounding noise by ~0 would turn it into a strong spurious signal, so it is set to 0 -- the value
// every other cell has on average. Throws std::invalid_argument for an empty series.
void standardize_cells(Eigen::MatrixXd& frames, double min_std = 1e-9);
// The same with given statistics (e.g. those of a reference series).
void standardize_cells(Eigen::MatrixXd& frames, const CellStatistics& stats, double min_std = 1e-9);

// Subtracts the first frame from every frame (the first becomes all zeros), so that the grip
// force before an action does not count, only the changes it causes.
void subtract_first_frame(Eigen::MatrixXd& frames);

}  // namespace tactus
