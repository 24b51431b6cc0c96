"""tactus.tactile: tactile analysis, the code behind `tactus-headless similarity / pca / phases / dtw`.

Frames are numpy arrays with one frame per row, (n, cells) in the layout's cell order (pad-major,
row-major in a pad: the p0_r0_c0 ... columns of a frames CSV) or (n, pads, rows, cols) as
TactileFrame.pressure_kpa stacks; `layout` defaults to the thesis's two 8 x 8 pads. Results are new arrays.
"""
from ._core.tactile import (Pca, alignment_motion, cell_statistics, dtw, dtw_matrix, load_pca, pca, phases,
                            read_frames_csv, similarity, similarity_cross, standardize, subtract_first_frame, warp)

__all__ = ["Pca", "alignment_motion", "cell_statistics", "dtw", "dtw_matrix", "load_pca", "pca", "phases",
           "read_frames_csv", "similarity", "similarity_cross", "standardize", "subtract_first_frame", "warp"]
