#include "calibration/image_pairs.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>

#include "calibration/calibration_file.h"
#include "core/error.h"
#include "core/image_io.h"

namespace smart {
namespace {

bool isImageFile(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return ext == ".jpg" || ext == ".jpeg" || ext == ".png";
}

cv::Mat readPairImage(const std::filesystem::path& path) {
  return readImageFile(path, cv::IMREAD_GRAYSCALE);
}

}  // namespace

std::vector<ImagePair> listImagePairs(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  require(fs::is_directory(dir, ec), "--images " + dir.string() + ": not a folder");
  std::map<std::string, ImagePair> by_suffix;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file(ec) || !isImageFile(entry.path())) continue;
    if (name.rfind("left", 0) == 0)
      by_suffix[name.substr(4)].left = entry.path();
    else if (name.rfind("right", 0) == 0)
      by_suffix[name.substr(5)].right = entry.path();
  }
  require(!ec, "--images " + dir.string() + ": cannot list the folder: " + ec.message());
  std::vector<ImagePair> pairs;
  for (auto& [suffix, pair] : by_suffix) pairs.push_back(pair);
  require(!pairs.empty(), "--images " + dir.string() +
                              ": no images named left<suffix> and right<suffix> (.jpg, .png)");
  return pairs;
}

std::vector<ImagePair> readImageList(const std::filesystem::path& list) {
  const std::string file = list.string();
  std::error_code ec;
  require(std::filesystem::is_regular_file(list, ec), "--list " + file + ": no such file");
  std::shared_ptr<cv::FileStorage> storage;
  try {
    storage = openFileStorageWithin(file, kFileStorageParseTimeout);
  } catch (const SmartError& e) {
    throw SmartError("--list " + std::string(e.what()));
  } catch (const std::exception&) {
    throw SmartError("--list " + file + ": not an OpenCV FileStorage YAML/XML image list");
  }
  const cv::FileStorage& fs = *storage;
  require(fs.isOpened(), "--list " + file + ": not an OpenCV FileStorage YAML/XML image list");
  const cv::FileNode names = fs.getFirstTopLevelNode();
  require(names.isSeq() && names.size() > 0,
          "--list " + file +
              ": expected a sequence of image names (imagelist), left and right "
              "alternating");
  require(names.size() % 2 == 0, "--list " + file + ": " + std::to_string(names.size()) +
                                     " image names, expected an even number (left, right, ...)");
  const std::filesystem::path folder = list.parent_path();
  std::vector<ImagePair> pairs;
  for (size_t i = 0; i < names.size(); i += 2) {
    require(names[i].isString() && names[i + 1].isString(),
            "--list " + file + ": entry " + std::to_string(i + 1) + " is not a file name");
    const std::filesystem::path left = names[i].string(), right = names[i + 1].string();
    pairs.push_back(
        {left.is_absolute() ? left : folder / left, right.is_absolute() ? right : folder / right});
  }
  return pairs;
}

BoardViews findBoardViews(const std::vector<ImagePair>& pairs, const ChessboardSpec& board,
                          const std::string& what) {
  BoardViews views;
  std::filesystem::path first;
  int images = 0, boards = 0;
  for (const ImagePair& pair : pairs) {
    ++views.offered;
    if (pair.left.empty() || pair.right.empty()) {
      const std::filesystem::path& has = pair.left.empty() ? pair.right : pair.left;
      views.skipped.push_back(has.filename().string() + ": no " +
                              (pair.left.empty() ? "left" : "right") + " image beside it");
      continue;
    }
    std::optional<std::vector<cv::Point2f>> corners[2];
    const std::filesystem::path* paths[2] = {&pair.left, &pair.right};
    cv::Mat images_of_pair[2];
    for (int e = 0; e < 2; ++e) {
      const cv::Mat image = readPairImage(*paths[e]);
      images_of_pair[e] = image;
      ++images;
      if (first.empty()) {
        first = *paths[e];
        views.image_size = image.size();
      }
      require(image.size() == views.image_size,
              "image " + paths[e]->string() + " is " + std::to_string(image.cols) + "x" +
                  std::to_string(image.rows) + " but " + first.string() + " is " +
                  std::to_string(views.image_size.width) + "x" +
                  std::to_string(views.image_size.height) + ": all images have one size");
      corners[e] = findChessboard(image, board);
      boards += corners[e].has_value();
    }
    const std::string name = pair.left.filename().string() + " " + pair.right.filename().string();
    if (corners[0] && corners[1]) {
      views.addColours(images_of_pair[0], images_of_pair[1], *corners[0], *corners[1], board);
      views.left.push_back(std::move(*corners[0]));
      views.right.push_back(std::move(*corners[1]));
      views.names.push_back(name);
    } else {
      views.skipped.push_back(
          name + ": board not found in the " +
          (corners[0] || corners[1] ? (corners[0] ? "right" : "left") : "left and right") +
          " image");
    }
  }
  require(boards > 0 || images == 0, what + ": the " + board.text() +
                                         " board (inner corners) is in none of the " +
                                         std::to_string(images) +
                                         " images (check --board: a board of 10x7 squares has 9x6 "
                                         "inner corners)");
  return views;
}

}  // namespace smart
