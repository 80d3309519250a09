// Writes the workshop scene's marker and chessboard textures (tests/sim/workshop_textures.h) as PNGs:
//   sim_make_workshop_textures <folder>   (the committed ones live in models/textures/)
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "workshop_textures.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <output folder>\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const bool ok = cv::imwrite(dir + "/" + workshop_textures::kMarkerFile, workshop_textures::MarkerImage()) &&
                  cv::imwrite(dir + "/" + workshop_textures::kChargingMarkerFile,
                              workshop_textures::MarkerImage(workshop_textures::kChargingMarkerId)) &&
                  cv::imwrite(dir + "/" + workshop_textures::kChessboardFile, workshop_textures::ChessboardImage());
  if (!ok) {
    std::fprintf(stderr, "cannot write into %s\n", dir.c_str());
    return 1;
  }
  return 0;
}
