// MOTChallenge 2D box files (Milan et al. 2016, "MOT16: A benchmark for multi-object tracking", Sec. 3.3 and
// Table 3; the MOT15-2D / MOT16 / MOT17 layout) for the wheelchair's door and handle tracks, so that anyone can
// recompute the CLEAR MOT and IDF1 figures of ScoreMot with py-motmetrics (io.loadtxt fmt='mot15-2D',
// apps.eval_motchallenge) or TrackEval (MotChallenge2DBox), and a reader that turns the files back into MotFrames.
//
// Layout under a root folder, one sequence per class (py-motmetrics and TrackEval have no notion of classes beyond
// MOT's pedestrian, so a door track could otherwise match a handle):
//   <root>/gt/<name>/seqinfo.ini                 [Sequence] name, imDir, frameRate, seqLength, imWidth, imHeight,
//                                                imExt, plus objectClass (the class held; other tools ignore it)
//   <root>/gt/<name>/gt/gt.txt                   frame,id,bb_left,bb_top,bb_width,bb_height,conf,class,visibility
//   <root>/trackers/<tracker>/data/<name>.txt    frame,id,bb_left,bb_top,bb_width,bb_height,conf,x,y,z
//   <root>/seqmap.txt                            "name" and one sequence name a line (TrackEval's SEQMAP_FILE)
// py-motmetrics: `python -m motmetrics.apps.eval_motchallenge <root>/gt <root>/trackers/<tracker>/data`.
// TrackEval: GT_FOLDER=<root>/gt, TRACKERS_FOLDER=<root>/trackers, SKIP_SPLIT_FOL=True, SEQMAP_FILE=<root>/seqmap.txt.
// ScoreMot's figures are py-motmetrics' (its per-sequence rows, and OVERALL for the pooled ones); TrackEval's CLEAR
// differs in details (its MOTP is a mean IoU, for one), so agreement is claimed for py-motmetrics only. A side without
// any box gives an empty file: TrackEval reads it, py-motmetrics' loader (pandas) refuses it.
//
// Rows: frames are 1-based (MotFrame index + 1); rows sorted by frame, then id; comma-separated, numbers in the
// shortest form that reads back to the same double. gt rows: conf 1 (considered), class 1 (MOT's pedestrian, so
// TrackEval's default class evaluates them), visibility 1 (the box is the visible part already). Result rows: conf is
// the hypothesis box's score, x, y, z are -1.
//
// Boxes: ours (perception/box_detection.h) have pixel centres at integer coordinates and cover [x, x + width); the
// MOTChallenge box gives the 1-based column and row of its top-left pixel. A box starting at pixel c (0-based), i.e.
// x = c - 0.5, has bb_left = c + 1: bb_left = x + 1.5 and bb_top = y + 1.5; width and height are unchanged, so the
// IoU of two boxes (translation-invariant; py-motmetrics' iou_matrix takes x, y, w, h as they are, after its own
// -1 shift) is the IoU ScoreMot used, up to the rounding of the 1.5 shift (a last-bit difference, which matters only
// for an IoU within ~1e-15 of the gate). Ground-truth boxes from the simulator (x = umin - 0.5) give integer bb_left.
#pragma once

#include <string>
#include <vector>

#include "scenarios/wheelchair/scoring.h"

namespace scenarios {

// What seqinfo.ini says of a sequence.
struct MotChallengeSequenceInfo {
  std::string name;
  std::string class_name;  // objectClass: the one class whose boxes the sequence holds
  double frame_rate = 0.0;
  int length = 0;  // seqLength: frames 1..length
  int width = 0, height = 0;
  std::string im_dir = "img1", im_ext = ".png";  // MOT's defaults; no images are written
};

// The text of gt.txt / a result file / seqinfo.ini for the boxes of `class_name` in `frames`. Throws
// std::invalid_argument for a negative id (TrackEval indexes arrays by id) or an empty class name.
std::string FormatMotChallengeGt(const std::vector<MotFrame>& frames, const std::string& class_name);
std::string FormatMotChallengeResults(const std::vector<MotFrame>& frames, const std::string& class_name);
std::string FormatMotChallengeSeqinfo(const MotChallengeSequenceInfo& info);

// Writes the sequence `name` holding the boxes of `class_name` (gt folder with seqinfo.ini, and the tracker's result
// file), creating folders as needed and replacing an earlier sequence of that name. Each part is written to a
// temporary name and renamed into place, so a failure leaves no half-written sequence. Throws std::invalid_argument
// as the Format functions and for a name that is empty or holds '/', std::runtime_error when writing fails.
void WriteMotChallengeSequence(const std::string& root, const std::string& name, const std::vector<MotFrame>& frames,
                               double frame_rate, int width, int height, const std::string& class_name,
                               const std::string& tracker = "sort");

// One sequence per class appearing in `frames` (truth or hypotheses), named <prefix>_<class> (e.g. seed3_door,
// seed3_handle); returns the names written, in class order.
std::vector<std::string> WriteMotChallengeSequences(const std::string& root, const std::string& prefix,
                                                    const std::vector<MotFrame>& frames, double frame_rate, int width,
                                                    int height, const std::string& tracker = "sort");

// <root>/seqmap.txt listing `names` (all sequences of an evaluation).
void WriteMotChallengeSeqmap(const std::string& root, const std::vector<std::string>& names);

// A sequence read back.
struct MotChallengeSequence {
  MotChallengeSequenceInfo info;
  std::vector<MotFrame> frames;  // info.length frames; frame k of the files is frames[k - 1]
};

// Parses gt.txt and result text into `length` frames of class `class_name` (boxes converted back: x = bb_left - 1.5).
// gt rows with conf < 1 are left out, as py-motmetrics does with min_confidence=1; the class and visibility columns
// are not read. Truth boxes get distance_m 0 (not in the files). Separators: commas and/or whitespace, as
// motmetrics reads them. Throws std::invalid_argument naming `gt_source` / `results_source`, the line and what was
// expected for a malformed row or a frame outside 1..length.
std::vector<MotFrame> ParseMotChallenge(const std::string& gt_text, const std::string& results_text,
                                        const std::string& class_name, int length,
                                        const std::string& gt_source = "gt.txt",
                                        const std::string& results_source = "results");

// Reads the sequence `name` written by WriteMotChallengeSequence. Throws std::invalid_argument for a missing file
// or key, or a malformed one (naming the file).
MotChallengeSequence ReadMotChallengeSequence(const std::string& root, const std::string& name,
                                              const std::string& tracker = "sort");

}  // namespace scenarios
