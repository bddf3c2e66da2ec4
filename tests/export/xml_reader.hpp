// A minimal XML reader for the export tests: elements, attributes, text, comments and
// the declaration; throws std::runtime_error on malformed input (mismatched tags, a raw
// '<' in text, "--" inside a comment, unknown entities).
#pragma once

#include <cctype>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sitfly::test_support {

struct Node {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<std::unique_ptr<Node>> children;
  std::string text;
  std::vector<const Node*> all(const std::string& n) const {
    std::vector<const Node*> out;
    for (const auto& c : children) {
      if (c->name == n) {
        out.push_back(c.get());
      }
    }
    return out;
  }
  const Node* child(const std::string& n) const {
    const auto v = all(n);
    return v.size() == 1 ? v[0] : nullptr;
  }
  std::string attribute(const std::string& n) const {
    for (const auto& [k, v] : attributes) {
      if (k == n) {
        return v;
      }
    }
    return "";
  }
};

class XmlReader {
 public:
  explicit XmlReader(std::string s) : s_(std::move(s)) {}
  std::unique_ptr<Node> document() {
    skip_misc();
    auto root = element();
    skip_misc();
    if (pos_ != s_.size()) {
      throw std::runtime_error("content after the root element");
    }
    return root;
  }

 private:
  void skip_space() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) {
      ++pos_;
    }
  }
  bool starts(const char* t) const { return s_.compare(pos_, std::strlen(t), t) == 0; }
  void skip_misc() {
    while (true) {
      skip_space();
      if (starts("<?")) {
        const auto e = s_.find("?>", pos_);
        if (e == std::string::npos)
          throw std::runtime_error("unterminated declaration");
        pos_ = e + 2;
      } else if (starts("<!--")) {
        const auto e = s_.find("-->", pos_ + 4);
        if (e == std::string::npos)
          throw std::runtime_error("unterminated comment");
        if (s_.substr(pos_ + 4, e - pos_ - 4).find("--") != std::string::npos)
          throw std::runtime_error("'--' inside a comment");
        pos_ = e + 3;
      } else {
        return;
      }
    }
  }
  std::string name() {
    const auto b = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) ||
                                s_[pos_] == '_' || s_[pos_] == '-' || s_[pos_] == ':')) {
      ++pos_;
    }
    if (b == pos_)
      throw std::runtime_error("expected a name at " + std::to_string(pos_));
    return s_.substr(b, pos_ - b);
  }
  static std::string unescape(const std::string& t) {
    std::string out;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] == '<')
        throw std::runtime_error("raw '<' in text");
      if (t[i] != '&') {
        out += t[i];
        continue;
      }
      const auto e = t.find(';', i);
      if (e == std::string::npos)
        throw std::runtime_error("bad entity");
      const auto ent = t.substr(i + 1, e - i - 1);
      if (ent == "amp")
        out += '&';
      else if (ent == "lt")
        out += '<';
      else if (ent == "gt")
        out += '>';
      else if (ent == "quot")
        out += '"';
      else if (ent == "apos")
        out += '\'';
      else
        throw std::runtime_error("unknown entity " + ent);
      i = e;
    }
    return out;
  }
  std::unique_ptr<Node> element() {
    if (!starts("<"))
      throw std::runtime_error("expected '<'");
    ++pos_;
    auto n = std::make_unique<Node>();
    n->name = name();
    while (true) {
      skip_space();
      if (starts("/>")) {
        pos_ += 2;
        return n;
      }
      if (starts(">")) {
        ++pos_;
        break;
      }
      const auto k = name();
      skip_space();
      if (!starts("="))
        throw std::runtime_error("expected '='");
      ++pos_;
      skip_space();
      const char q = s_[pos_];
      if (q != '"' && q != '\'')
        throw std::runtime_error("expected a quote");
      const auto e = s_.find(q, pos_ + 1);
      n->attributes.emplace_back(k, unescape(s_.substr(pos_ + 1, e - pos_ - 1)));
      pos_ = e + 1;
    }
    while (true) {
      const auto lt = s_.find('<', pos_);
      if (lt == std::string::npos)
        throw std::runtime_error("unterminated element " + n->name);
      n->text += unescape(s_.substr(pos_, lt - pos_));
      pos_ = lt;
      if (starts("<!--")) {
        skip_misc();
        continue;
      }
      if (starts("</")) {
        pos_ += 2;
        if (name() != n->name)
          throw std::runtime_error("mismatched end tag of " + n->name);
        skip_space();
        if (!starts(">"))
          throw std::runtime_error("expected '>'");
        ++pos_;
        return n;
      }
      n->children.push_back(element());
    }
  }
  std::string s_;
  std::size_t pos_ = 0;
};

}  // namespace sitfly::test_support
