#include "sim/sweep/shell_words.hpp"

#include <cctype>
#include <cstring>
#include <stdexcept>

namespace inlane::sim {
namespace {

bool needs_quotes(const std::string& word) {
  if (word.empty()) return true;
  for (const char c : word)
    if (!std::isalnum(static_cast<unsigned char>(c)) && std::strchr("_./:=+,%@-", c) == nullptr) return true;
  return false;
}

}  // namespace

std::string shell_join(const std::vector<std::string>& words) {
  std::string line;
  for (const auto& word : words) {
    if (!line.empty()) line += ' ';
    if (!needs_quotes(word)) {
      line += word;
      continue;
    }
    line += '\'';
    for (const char c : word) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += '\'';
  }
  return line;
}

std::vector<std::string> shell_split(const std::string& line) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
      continue;
    }
    in_word = true;
    if (c == '\'') {
      const auto close = line.find('\'', i + 1);
      if (close == std::string::npos) throw std::invalid_argument("unterminated ' in: " + line);
      word += line.substr(i + 1, close - i - 1);
      i = close;
    } else if (c == '"') {
      for (++i; i < line.size() && line[i] != '"'; ++i) {
        if (line[i] == '\\' && i + 1 < line.size() && std::strchr("\"\\$`", line[i + 1]) != nullptr) ++i;
        word += line[i];
      }
      if (i >= line.size()) throw std::invalid_argument("unterminated \" in: " + line);
    } else if (c == '\\' && i + 1 < line.size()) {
      word += line[++i];
    } else {
      word += c;
    }
  }
  if (in_word) words.push_back(word);
  return words;
}

}  // namespace inlane::sim
