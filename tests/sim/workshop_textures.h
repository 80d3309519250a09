// The printed targets of the workshop scene (scenes/workshop.xml, paper 002 Sec. 3-4): the docking station's
// ArUco marker and the wrist camera's chessboard, as images. tests/sim/make_workshop_textures.cc writes them to
// models/textures/; tests/sim/workshop_scene_test.cc checks the committed PNGs are exactly these and detectable.
#pragma once

#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>

namespace workshop_textures {

// ArUco marker of the workstation's docking station: DICT_4X4_50 id 7. Its black square is 6 cells (4 x 4 data bits in a one-cell black border); the
// texture adds a white quiet zone of one cell on every side, so the texture is 8 cells = 600 px wide and the black
// square takes 6/8 of it (0.15 m of a 0.20 m plane in the scene).
constexpr int kMarkerId = 7;
constexpr int kMarkerDictionary = cv::aruco::DICT_4X4_50;
constexpr int kMarkerCellPx = 75;
constexpr int kMarkerCells = 6;      // black square, in cells
constexpr int kMarkerQuietCells = 1; // white border each side, in cells
constexpr int kMarkerTexturePx = (kMarkerCells + 2 * kMarkerQuietCells) * kMarkerCellPx;  // 600
constexpr char kMarkerFile[] = "aruco_4x4_50_id7.png";
// The charging station's marker (the docking envelope is tested there, in a bay with a clear approach): id 8, the
// same layout.
constexpr int kChargingMarkerId = 8;
constexpr char kChargingMarkerFile[] = "aruco_4x4_50_id8.png";

inline cv::Mat MarkerImage(int id = kMarkerId) {
  cv::Mat marker;
  cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(kMarkerDictionary), id, kMarkerCells * kMarkerCellPx,
                        marker, 1);
  cv::Mat texture(kMarkerTexturePx, kMarkerTexturePx, CV_8UC1, cv::Scalar(255));
  marker.copyTo(texture(cv::Rect(kMarkerQuietCells * kMarkerCellPx, kMarkerQuietCells * kMarkerCellPx, marker.cols,
                                 marker.rows)));
  return texture;
}

// Chessboard: 10 x 7 squares (9 x 6 inner corners), 60 px each, in a white border of one square; the top-left square
// is black. 720 x 540 px; printed at 0.03 m per square (0.36 x 0.27 m with the border).
constexpr int kBoardInnerCols = 9;  // inner corners along a row (cv::Size width)
constexpr int kBoardInnerRows = 6;
constexpr int kBoardSquarePx = 60;
constexpr int kBoardBorderSquares = 1;
constexpr char kChessboardFile[] = "chessboard_9x6.png";

inline cv::Mat ChessboardImage() {
  const int cols = kBoardInnerCols + 1, rows = kBoardInnerRows + 1;
  const int border = kBoardBorderSquares * kBoardSquarePx;
  cv::Mat img((rows + 2 * kBoardBorderSquares) * kBoardSquarePx, (cols + 2 * kBoardBorderSquares) * kBoardSquarePx,
              CV_8UC1, cv::Scalar(255));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if ((r + c) % 2 == 0) {
        img(cv::Rect(border + c * kBoardSquarePx, border + r * kBoardSquarePx, kBoardSquarePx, kBoardSquarePx)) = 0;
      }
    }
  }
  return img;
}

}  // namespace workshop_textures
