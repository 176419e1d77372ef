#pragma once
// Tokenizer: the project's own word-level tokenizer for the text encoder (the role Qwen's
// tokenizer plays in the paper, Appendix "Model"). The vocabulary is built from the dataset's
// instruction texts plus every word of the category ontology (so prompt B, "Grasp the {category}
// by the {part}", is always in vocabulary) and is stored with the checkpoint.
//
//   Tokenizer tok = Tokenizer::Build(texts);
//   std::vector<int> ids = tok.Encode("Grasp the mug by the handle", /*max_tokens=*/32);
//
// Words are lower-cased runs of letters and digits; every other character separates words.
// Id 0 is padding, 1 unknown, 2 the beginning-of-text marker every encoding starts with.
// Not a sub-word tokenizer: an unseen word maps to <unk>.
//
// Thread safety: const methods may be called concurrently.

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "absl/status/statusor.h"
#include "nlohmann/json.hpp"

namespace negrasp::model {

class Tokenizer {
 public:
  static constexpr int kPad = 0;
  static constexpr int kUnk = 1;
  static constexpr int kBos = 2;

  Tokenizer();  // only the three special tokens

  // Vocabulary of `texts` plus the ontology words, sorted for a deterministic id assignment.
  static Tokenizer Build(const std::vector<std::string>& texts);

  // Splits `text` into lower-case words.
  static std::vector<std::string> Words(std::string_view text);

  // <bos> followed by word ids, truncated to `max_tokens` ids in total. Never empty.
  std::vector<int> Encode(std::string_view text, int max_tokens) const;

  int vocab_size() const { return static_cast<int>(words_.size()); }
  const std::vector<std::string>& words() const { return words_; }

  nlohmann::json ToJson() const;
  static absl::StatusOr<Tokenizer> FromJson(const nlohmann::json& j);

 private:
  void Add(const std::string& word);
  std::vector<std::string> words_;
  std::unordered_map<std::string, int> index_;
};

}  // namespace negrasp::model
