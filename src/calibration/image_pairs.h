// Stereo pairs of chessboard images on disk: a folder of left<suffix>/right<suffix> files, or an
// OpenCV image list (stereo_calib.xml). In: a folder or a list file. Out: the pairs, and the
// board's corners found in them (BoardViews), with every skipped pair and why.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "calibration/chessboard.h"
#include "calibration/stereo_calibration.h"

namespace smart {

// One pair; a file without its partner has the other path empty (findBoardViews skips it).
struct ImagePair {
  std::filesystem::path left, right;
};

// Files left<suffix> and right<suffix> with the same suffix (.jpg, .jpeg, .png in any case) in
// dir, sorted by suffix. Throws SmartError naming dir when it is not a folder or holds no pair.
std::vector<ImagePair> listImagePairs(const std::filesystem::path& dir);

// An OpenCV FileStorage list as OpenCV's stereo_calib sample reads it: the first top-level node
// (imagelist) a sequence of file names, left and right alternating, relative to the list's folder.
std::vector<ImagePair> readImageList(const std::filesystem::path& list);

// Reads both images of every pair and finds the board in each. Throws SmartError naming the image
// when it cannot be read or its size differs from the first image's, and naming what when the board
// is in no image at all.
BoardViews findBoardViews(const std::vector<ImagePair>& pairs, const ChessboardSpec& board,
                          const std::string& what);

}  // namespace smart
