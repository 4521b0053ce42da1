// Helpers shared by the I/O tests: a scratch directory, file slurping, a minimal XML reader.
#pragma once

#include <doctest/doctest.h>

#include <atomic>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

namespace io_test {

namespace fs = std::filesystem;

/// A fresh directory under the system temp dir, removed at scope exit.
struct scratch_dir {
  fs::path path;
  scratch_dir() {
    static std::atomic<int> counter{0};
    path = fs::temp_directory_path() /
           ("rptdem_io_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~scratch_dir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  fs::path operator/(const std::string& name) const { return path / name; }
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

/// A parsed XML element: name, attributes, text content (concatenated), children.
struct xml_node {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::string text;
  std::vector<xml_node> children;

  const xml_node& child(const std::string& n) const {
    for (const auto& c : children)
      if (c.name == n) return c;
    throw std::runtime_error("no child <" + n + "> in <" + name + ">");
  }
  std::vector<const xml_node*> all(const std::string& n) const {
    std::vector<const xml_node*> out;
    for (const auto& c : children)
      if (c.name == n) out.push_back(&c);
    return out;
  }
};

/// A strict-enough XML parser for the files we write: prolog, elements, attributes in
/// double quotes, text, self-closing tags, the five predefined entities. Throws
/// std::runtime_error on anything malformed (unbalanced tags, bad attributes, junk after
/// the root), so a passing parse means the file is well-formed for these constructs.
class xml_parser {
 public:
  explicit xml_parser(std::string s) : s_(std::move(s)) {}
  xml_node parse() {
    skip_ws();
    if (s_.compare(i_, 5, "<?xml") == 0) {
      const auto e = s_.find("?>", i_);
      if (e == std::string::npos) fail("unterminated prolog");
      i_ = e + 2;
    }
    skip_ws();
    xml_node root = element();
    skip_ws();
    if (i_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& why) {
    throw std::runtime_error("xml: " + why + " at byte " + std::to_string(i_));
  }
  void skip_ws() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  std::string name() {
    const std::size_t b = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' ||
                              s_[i_] == '-' || s_[i_] == ':' || s_[i_] == '.'))
      ++i_;
    if (b == i_) fail("expected a name");
    return s_.substr(b, i_ - b);
  }
  std::string unescape(const std::string& t) {
    std::string out;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] == '<') fail("'<' in text or attribute");
      if (t[k] != '&') {
        out += t[k];
        continue;
      }
      const auto e = t.find(';', k);
      if (e == std::string::npos) fail("unterminated entity");
      const std::string ent = t.substr(k + 1, e - k - 1);
      if (ent == "amp") out += '&';
      else if (ent == "lt") out += '<';
      else if (ent == "gt") out += '>';
      else if (ent == "quot") out += '"';
      else if (ent == "apos") out += '\'';
      else fail("unknown entity &" + ent + ";");
      k = e;
    }
    return out;
  }
  xml_node element() {
    if (i_ >= s_.size() || s_[i_] != '<') fail("expected '<'");
    ++i_;
    xml_node n;
    n.name = name();
    while (true) {
      skip_ws();
      if (i_ >= s_.size()) fail("unterminated tag");
      if (s_.compare(i_, 2, "/>") == 0) {
        i_ += 2;
        return n;
      }
      if (s_[i_] == '>') {
        ++i_;
        break;
      }
      const std::string a = name();
      skip_ws();
      if (i_ >= s_.size() || s_[i_] != '=') fail("attribute without '='");
      ++i_;
      skip_ws();
      if (i_ >= s_.size() || s_[i_] != '"') fail("attribute value not in double quotes");
      const auto e = s_.find('"', i_ + 1);
      if (e == std::string::npos) fail("unterminated attribute value");
      if (n.attrs.count(a)) fail("duplicate attribute " + a);
      n.attrs[a] = unescape(s_.substr(i_ + 1, e - i_ - 1));
      i_ = e + 1;
    }
    while (true) {
      const auto lt = s_.find('<', i_);
      if (lt == std::string::npos) fail("missing </" + n.name + ">");
      n.text += unescape(s_.substr(i_, lt - i_));
      i_ = lt;
      if (s_.compare(i_, 2, "</") == 0) {
        i_ += 2;
        const std::string close = name();
        if (close != n.name) fail("</" + close + "> closes <" + n.name + ">");
        skip_ws();
        if (i_ >= s_.size() || s_[i_] != '>') fail("bad closing tag");
        ++i_;
        return n;
      }
      n.children.push_back(element());
    }
  }
  std::string s_;
  std::size_t i_ = 0;
};

inline xml_node parse_xml_file(const fs::path& p) { return xml_parser(slurp(p)).parse(); }

inline std::vector<double> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> out;
  std::string tok;
  while (in >> tok) out.push_back(std::stod(tok));
  return out;
}

}  // namespace io_test
