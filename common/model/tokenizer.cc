#include "common/model/tokenizer.h"

#include <algorithm>
#include <set>

#include "absl/strings/str_cat.h"
#include "common/ontology/ontology.h"
#include "common/text/text.h"

namespace negrasp::model {

Tokenizer::Tokenizer() {
  Add("<pad>");
  Add("<unk>");
  Add("<bos>");
}

void Tokenizer::Add(const std::string& word) {
  if (index_.count(word)) return;
  index_[word] = static_cast<int>(words_.size());
  words_.push_back(word);
}

std::vector<std::string> Tokenizer::Words(std::string_view text) { return text::LowerWords(text); }

Tokenizer Tokenizer::Build(const std::vector<std::string>& texts) {
  std::set<std::string> vocab;
  auto add_text = [&](std::string_view t) {
    for (auto& w : Words(t)) vocab.insert(std::move(w));
  };
  for (const auto& t : texts) add_text(t);
  // The ontology's words, so every prompt B and every part synonym is known.
  add_text("grasp the by");
  for (const auto& cat : ontology::Categories()) {
    add_text(cat.display);
    add_text(cat.noun);
    for (const auto& a : cat.aliases) add_text(a);
    for (const auto& p : cat.parts) {
      add_text(p.display);
      for (const auto& s : p.synonyms) add_text(s);
      add_text(p.side);
    }
  }
  Tokenizer tok;
  for (const auto& w : vocab) tok.Add(w);
  return tok;
}

std::vector<int> Tokenizer::Encode(std::string_view text, int max_tokens) const {
  std::vector<int> ids = {kBos};
  for (const auto& w : Words(text)) {
    if (static_cast<int>(ids.size()) >= max_tokens) break;
    auto it = index_.find(w);
    ids.push_back(it == index_.end() ? kUnk : it->second);
  }
  return ids;
}

nlohmann::json Tokenizer::ToJson() const { return nlohmann::json{{"words", words_}}; }

absl::StatusOr<Tokenizer> Tokenizer::FromJson(const nlohmann::json& j) {
  try {
    auto words = j.at("words").get<std::vector<std::string>>();
    if (words.size() < 3 || words[0] != "<pad>" || words[1] != "<unk>" || words[2] != "<bos>") {
      return absl::InvalidArgumentError("tokenizer vocabulary must start with <pad> <unk> <bos>");
    }
    Tokenizer tok;
    for (size_t i = 3; i < words.size(); ++i) tok.Add(words[i]);
    if (tok.vocab_size() != static_cast<int>(words.size())) {
      return absl::InvalidArgumentError("tokenizer vocabulary has duplicate words");
    }
    return tok;
  } catch (const nlohmann::json::exception& e) {
    return absl::InvalidArgumentError(absl::StrCat("bad tokenizer JSON: ", e.what()));
  }
}

}  // namespace negrasp::model
