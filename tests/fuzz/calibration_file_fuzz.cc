// libFuzzer harness: the calibration file reader (readCalibration, OpenCV FileStorage YAML) on
// arbitrary bytes; an accepted file is written back and read again. OpenCV's own parser errors
// must come out as SmartError naming the file.
#include <filesystem>

#include "calibration/calibration_file.h"
#include "core/error.h"
#include "fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path& path = smart::fuzz::writeInput(data, size, "_calibration.yml");
  try {
    const smart::StereoCalibration c = smart::readCalibration(path);
    smart::writeCalibration(path, c);
    smart::readCalibration(path);
  } catch (const smart::SmartError&) {
  }
  return 0;
}
