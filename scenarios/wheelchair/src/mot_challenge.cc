#include "scenarios/wheelchair/mot_challenge.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <tuple>

namespace scenarios {

namespace fs = std::filesystem;

namespace {

// Our box edge (pixel centres at integers) to MOTChallenge's 1-based top-left pixel, and back.
constexpr double kMotChallengeOffset = 1.5;

// Shortest text that reads back to the same double.
std::string Num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  if (r.ec != std::errc()) throw std::logic_error("MOTChallenge: cannot format a number");
  return std::string(buf, r.ptr);
}

void CheckClassName(const std::string& class_name) {
  if (class_name.empty()) throw std::invalid_argument("MOTChallenge sequence needs a class name");
}

void CheckId(int id, const char* what, size_t frame) {
  if (id < 0) {
    throw std::invalid_argument(std::string("MOTChallenge files need non-negative ids: ") + what + " id " +
                                std::to_string(id) + " in frame " + std::to_string(frame + 1));
  }
}

// One row: frame (1-based), id, then the box converted to MOTChallenge's coordinates.
struct Row {
  size_t frame;
  int id;
  const perception::BoxDetection* box;
  bool operator<(const Row& o) const { return std::tie(frame, id) < std::tie(o.frame, o.id); }
};

std::string BoxFields(const perception::BoxDetection& b) {
  return Num(b.x + kMotChallengeOffset) + "," + Num(b.y + kMotChallengeOffset) + "," + Num(b.width) + "," +
         Num(b.height);
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
  f.close();
  if (!f) throw std::runtime_error("cannot write " + path.string());
}

// Writes `text` beside `path` and renames it into place.
void WriteFileReplacing(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  const fs::path tmp = path.string() + ".partial";
  WriteText(tmp, text);
  fs::rename(tmp, path);
}

std::string ReadText(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::invalid_argument("cannot read " + path.string() + " (missing MOTChallenge file)");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Splits a row on commas and whitespace (motmetrics: sep r'\s+|\t+|,' with skipinitialspace).
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool after_comma = false;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
      after_comma = true;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      if (!cur.empty()) {
        out.push_back(cur);
        cur.clear();
        after_comma = false;
      }
    } else {
      cur += c;
      after_comma = false;
    }
  }
  if (!cur.empty() || after_comma) out.push_back(cur);
  return out;
}

double ParseNumber(const std::string& s, const std::string& where, const char* field) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) {
    throw std::invalid_argument(where + ": " + field + " must be a number, got '" + s + "'");
  }
  return v;
}

int ParseInt(const std::string& s, const std::string& where, const char* field) {
  const double v = ParseNumber(s, where, field);
  if (v != static_cast<double>(static_cast<long long>(v)) || v < -2147483648.0 || v > 2147483647.0) {
    throw std::invalid_argument(where + ": " + field + " must be an integer, got '" + s + "'");
  }
  return static_cast<int>(v);
}

// Calls row(where, fields) for every non-empty line that has at least `min_fields` fields.
template <typename F>
void ForEachRow(const std::string& text, const std::string& source, size_t min_fields, const F& row) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto fields = Fields(line);
    if (fields.empty()) continue;
    const std::string where = source + ":" + std::to_string(line_no);
    if (fields.size() < min_fields) {
      throw std::invalid_argument(where + ": expected at least " + std::to_string(min_fields) +
                                  " fields (frame, id, bb_left, bb_top, bb_width, bb_height, conf, ...), got " +
                                  std::to_string(fields.size()));
    }
    row(where, fields);
  }
}

size_t FrameIndex(const std::vector<std::string>& f, const std::string& where, int length) {
  const int frame = ParseInt(f[0], where, "frame");
  if (frame < 1 || frame > length) {
    throw std::invalid_argument(where + ": frame " + std::to_string(frame) + " outside 1.." + std::to_string(length) +
                                " (seqLength)");
  }
  return static_cast<size_t>(frame - 1);
}

perception::BoxDetection ParseBox(const std::vector<std::string>& f, const std::string& where,
                                  const std::string& class_name, double score) {
  perception::BoxDetection b;
  b.class_name = class_name;
  b.score = score;
  b.x = ParseNumber(f[2], where, "bb_left") - kMotChallengeOffset;
  b.y = ParseNumber(f[3], where, "bb_top") - kMotChallengeOffset;
  b.width = ParseNumber(f[4], where, "bb_width");
  b.height = ParseNumber(f[5], where, "bb_height");
  return b;
}

void CheckSequenceName(const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..") {
    throw std::invalid_argument("MOTChallenge sequence name must be a plain folder name, got '" + name + "'");
  }
}

}  // namespace

std::string FormatMotChallengeGt(const std::vector<MotFrame>& frames, const std::string& class_name) {
  CheckClassName(class_name);
  std::vector<Row> rows;
  for (size_t f = 0; f < frames.size(); ++f) {
    for (const auto& t : frames[f].truth) {
      if (t.class_name != class_name) continue;
      CheckId(t.object_id, "object", f);
      rows.push_back({f + 1, t.object_id, &t.box});
    }
  }
  std::sort(rows.begin(), rows.end());
  std::string out;
  for (const auto& r : rows) {
    out += std::to_string(r.frame) + "," + std::to_string(r.id) + "," + BoxFields(*r.box) + ",1,1,1\n";
  }
  return out;
}

std::string FormatMotChallengeResults(const std::vector<MotFrame>& frames, const std::string& class_name) {
  CheckClassName(class_name);
  std::vector<Row> rows;
  for (size_t f = 0; f < frames.size(); ++f) {
    for (const auto& h : frames[f].hypotheses) {
      if (h.class_name != class_name) continue;
      CheckId(h.track_id, "track", f);
      rows.push_back({f + 1, h.track_id, &h.box});
    }
  }
  std::sort(rows.begin(), rows.end());
  std::string out;
  for (const auto& r : rows) {
    out += std::to_string(r.frame) + "," + std::to_string(r.id) + "," + BoxFields(*r.box) + "," + Num(r.box->score) +
           ",-1,-1,-1\n";
  }
  return out;
}

std::string FormatMotChallengeSeqinfo(const MotChallengeSequenceInfo& info) {
  return "[Sequence]\nname=" + info.name + "\nimDir=" + info.im_dir + "\nframeRate=" + Num(info.frame_rate) +
         "\nseqLength=" + std::to_string(info.length) + "\nimWidth=" + std::to_string(info.width) +
         "\nimHeight=" + std::to_string(info.height) + "\nimExt=" + info.im_ext + "\nobjectClass=" + info.class_name +
         "\n";
}

void WriteMotChallengeSequence(const std::string& root, const std::string& name, const std::vector<MotFrame>& frames,
                               double frame_rate, int width, int height, const std::string& class_name,
                               const std::string& tracker) {
  CheckSequenceName(name);
  CheckSequenceName(tracker);
  MotChallengeSequenceInfo info;
  info.name = name;
  info.class_name = class_name;
  info.frame_rate = frame_rate;
  info.length = static_cast<int>(frames.size());
  info.width = width;
  info.height = height;
  // Format everything first: bad input throws before anything is touched.
  const std::string gt = FormatMotChallengeGt(frames, class_name);
  const std::string results = FormatMotChallengeResults(frames, class_name);
  const std::string seqinfo = FormatMotChallengeSeqinfo(info);
  try {
    const fs::path gt_root = fs::path(root) / "gt";
    const fs::path partial = gt_root / ("." + name + ".partial");
    const fs::path final_dir = gt_root / name;
    fs::remove_all(partial);
    fs::create_directories(partial / "gt");
    WriteText(partial / "seqinfo.ini", seqinfo);
    WriteText(partial / "gt" / "gt.txt", gt);
    fs::remove_all(final_dir);
    fs::rename(partial, final_dir);
    WriteFileReplacing(fs::path(root) / "trackers" / tracker / "data" / (name + ".txt"), results);
  } catch (const fs::filesystem_error& e) {
    throw std::runtime_error("writing MOTChallenge sequence '" + name + "' under " + root + ": " + e.what());
  }
}

std::vector<std::string> WriteMotChallengeSequences(const std::string& root, const std::string& prefix,
                                                    const std::vector<MotFrame>& frames, double frame_rate, int width,
                                                    int height, const std::string& tracker) {
  std::set<std::string> classes;
  for (const auto& f : frames) {
    for (const auto& t : f.truth) classes.insert(t.class_name);
    for (const auto& h : f.hypotheses) classes.insert(h.class_name);
  }
  std::vector<std::string> names;
  for (const auto& cls : classes) {
    names.push_back(prefix + "_" + cls);
    WriteMotChallengeSequence(root, names.back(), frames, frame_rate, width, height, cls, tracker);
  }
  return names;
}

void WriteMotChallengeSeqmap(const std::string& root, const std::vector<std::string>& names) {
  std::string text = "name\n";
  for (const auto& n : names) {
    CheckSequenceName(n);
    text += n + "\n";
  }
  try {
    WriteFileReplacing(fs::path(root) / "seqmap.txt", text);
  } catch (const fs::filesystem_error& e) {
    throw std::runtime_error("writing MOTChallenge seqmap under " + root + ": " + e.what());
  }
}

std::vector<MotFrame> ParseMotChallenge(const std::string& gt_text, const std::string& results_text,
                                        const std::string& class_name, int length, const std::string& gt_source,
                                        const std::string& results_source) {
  if (length < 0) throw std::invalid_argument(gt_source + ": seqLength must not be negative");
  std::vector<MotFrame> frames(static_cast<size_t>(length));
  ForEachRow(gt_text, gt_source, 7, [&](const std::string& where, const std::vector<std::string>& f) {
    const size_t k = FrameIndex(f, where, length);
    TruthBox t;
    t.object_id = ParseInt(f[1], where, "id");
    t.class_name = class_name;
    const double conf = ParseNumber(f[6], where, "conf");
    t.box = ParseBox(f, where, class_name, 1.0);
    if (conf < 1.0) return;  // not considered (py-motmetrics: min_confidence=1)
    frames[k].truth.push_back(std::move(t));
  });
  ForEachRow(results_text, results_source, 7, [&](const std::string& where, const std::vector<std::string>& f) {
    const size_t k = FrameIndex(f, where, length);
    TrackHypothesis h;
    h.track_id = ParseInt(f[1], where, "id");
    h.class_name = class_name;
    h.box = ParseBox(f, where, class_name, ParseNumber(f[6], where, "conf"));
    frames[k].hypotheses.push_back(std::move(h));
  });
  return frames;
}

MotChallengeSequence ReadMotChallengeSequence(const std::string& root, const std::string& name,
                                              const std::string& tracker) {
  CheckSequenceName(name);
  CheckSequenceName(tracker);
  const fs::path seq = fs::path(root) / "gt" / name;
  const fs::path ini_path = seq / "seqinfo.ini";
  std::map<std::string, std::string> ini;
  {
    std::istringstream in(ReadText(ini_path));
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const auto eq = line.find('=');
      if (line.empty() || line[0] == '[' || line[0] == ';' || line[0] == '#' || eq == std::string::npos) continue;
      auto trim = [](std::string s) {
        const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
        return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
      };
      ini[trim(line.substr(0, eq))] = trim(line.substr(eq + 1));
    }
  }
  auto key = [&](const char* k) -> const std::string& {
    const auto it = ini.find(k);
    if (it == ini.end()) throw std::invalid_argument(ini_path.string() + ": missing key '" + k + "'");
    return it->second;
  };
  const std::string where = ini_path.string();
  MotChallengeSequence out;
  out.info.name = key("name");
  out.info.class_name = key("objectClass");
  out.info.frame_rate = ParseNumber(key("frameRate"), where, "frameRate");
  out.info.length = ParseInt(key("seqLength"), where, "seqLength");
  out.info.width = ParseInt(key("imWidth"), where, "imWidth");
  out.info.height = ParseInt(key("imHeight"), where, "imHeight");
  if (ini.count("imDir")) out.info.im_dir = ini.at("imDir");
  if (ini.count("imExt")) out.info.im_ext = ini.at("imExt");
  const fs::path gt_path = seq / "gt" / "gt.txt";
  const fs::path results_path = fs::path(root) / "trackers" / tracker / "data" / (name + ".txt");
  out.frames = ParseMotChallenge(ReadText(gt_path), ReadText(results_path), out.info.class_name, out.info.length,
                                 gt_path.string(), results_path.string());
  return out;
}

}  // namespace scenarios
