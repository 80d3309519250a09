// Helpers of the scenario output tests: scratch files, reading them back, and a strict little XML parser that
// stands in for a CI's JUnit reader.
#pragma once

#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace scenarios::test_support {

inline std::string TempPath(const std::string& name) {
  const std::string path = ::testing::TempDir() + "scenario_output_test_" + name;
  std::remove(path.c_str());
  return path;
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

inline std::size_t Count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1)) ++n;
  return n;
}

// ---- A strict little XML parser: throws on anything a conforming parser would reject that our writer could
// plausibly produce (unbalanced tags, raw '<' or '&' in text or attributes, unknown entities, bad quoting).
struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;  // unescaped
  std::vector<XmlElement> children;
  std::string text;  // unescaped, direct text only

  std::vector<const XmlElement*> All(const std::string& n) const {
    std::vector<const XmlElement*> out;
    for (const XmlElement& c : children) {
      if (c.name == n) out.push_back(&c);
      for (const XmlElement* d : c.All(n)) out.push_back(d);
    }
    return out;
  }
};

class StrictXmlParser {
 public:
  explicit StrictXmlParser(std::string s) : s_(std::move(s)) {}

  XmlElement ParseDocument() {
    SkipMisc();
    XmlElement root = ParseElement();
    SkipMisc();
    if (i_ != s_.size()) Fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error("XML error at offset " + std::to_string(i_) + ": " + what);
  }
  bool StartsWith(const char* p) const { return s_.compare(i_, std::char_traits<char>::length(p), p) == 0; }
  void SkipSpace() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void SkipMisc() {
    for (;;) {
      SkipSpace();
      if (StartsWith("<?")) {
        const auto e = s_.find("?>", i_);
        if (e == std::string::npos) Fail("unterminated processing instruction");
        i_ = e + 2;
      } else if (StartsWith("<!--")) {
        const auto e = s_.find("-->", i_);
        if (e == std::string::npos) Fail("unterminated comment");
        i_ = e + 3;
      } else {
        return;
      }
    }
  }
  std::string Name() {
    const std::size_t b = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' || s_[i_] == '-' ||
                              s_[i_] == ':' || s_[i_] == '.'))
      ++i_;
    if (b == i_) Fail("expected a name");
    return s_.substr(b, i_ - b);
  }
  std::string Unescape(const std::string& raw) const {
    std::string out;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] == '<') throw std::runtime_error("raw '<' in character data: " + raw);
      if (raw[k] != '&') {
        out += raw[k];
        continue;
      }
      const auto semi = raw.find(';', k);
      if (semi == std::string::npos) throw std::runtime_error("raw '&' in character data: " + raw);
      const std::string ent = raw.substr(k + 1, semi - k - 1);
      if (ent == "amp") out += '&';
      else if (ent == "lt") out += '<';
      else if (ent == "gt") out += '>';
      else if (ent == "quot") out += '"';
      else if (ent == "apos") out += '\'';
      else if (ent.size() > 1 && ent[0] == '#') {
        const long code = ent[1] == 'x' ? std::stol(ent.substr(2), nullptr, 16) : std::stol(ent.substr(1));
        if (code >= 0x80) throw std::runtime_error("test parser handles ASCII references only");
        if (code < 0x20 && code != 9 && code != 10 && code != 13)
          throw std::runtime_error("reference to a character XML 1.0 forbids");
        out += static_cast<char>(code);
      } else {
        throw std::runtime_error("unknown entity &" + ent + ";");
      }
      k = semi;
    }
    return out;
  }
  XmlElement ParseElement() {
    if (!StartsWith("<")) Fail("expected '<'");
    ++i_;
    XmlElement e;
    e.name = Name();
    for (;;) {
      SkipSpace();
      if (StartsWith("/>")) {
        i_ += 2;
        return e;
      }
      if (StartsWith(">")) {
        ++i_;
        break;
      }
      const std::string attr = Name();
      SkipSpace();
      if (!StartsWith("=")) Fail("expected '=' after attribute " + attr);
      ++i_;
      SkipSpace();
      if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\'')) Fail("unquoted attribute " + attr);
      const char q = s_[i_++];
      const auto end = s_.find(q, i_);
      if (end == std::string::npos) Fail("unterminated attribute " + attr);
      if (e.attributes.count(attr)) Fail("duplicate attribute " + attr);
      e.attributes[attr] = Unescape(s_.substr(i_, end - i_));
      i_ = end + 1;
    }
    for (;;) {
      const auto lt = s_.find('<', i_);
      if (lt == std::string::npos) Fail("unterminated element " + e.name);
      e.text += Unescape(s_.substr(i_, lt - i_));
      i_ = lt;
      if (StartsWith("</")) {
        i_ += 2;
        const std::string closing = Name();
        if (closing != e.name) Fail("</" + closing + "> closes <" + e.name + ">");
        SkipSpace();
        if (!StartsWith(">")) Fail("expected '>'");
        ++i_;
        return e;
      }
      if (StartsWith("<!--")) {
        SkipMisc();
        continue;
      }
      e.children.push_back(ParseElement());
    }
  }

  std::string s_;
  std::size_t i_ = 0;
};

}  // namespace scenarios::test_support
