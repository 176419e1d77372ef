#pragma once
// Text plumbing shared by the parser, the instruction writers, the model's tokenizer and the
// grounding features: apostrophe folding, one word splitter, and one 64-bit FNV-1a hash.
//
//   LowerWords("Grasp the Mug!")                  == {"grasp", "the", "mug"}
//   LowerWords("don't", {Apostrophes::kInner})    == {"don't"}
//   FoldTypographicApostrophes("don\u2019t")      == "don't"
//   HashHex(Fnv1a("mug_handle"))                  == "ab611b221e298d95"
//
// Words are byte-based: ASCII letters and digits are word characters (lower-cased), and with
// WordOptions::non_ascii every byte >= 0x80 is too, so UTF-8 letters stay inside a word
// unchanged. The callers' older splitters differed only in these options; each keeps its own.
//
// What it is not: a linguistic tokenizer (the rule parser's tokenizer keeps punctuation and
// positions, services/parser/rules/tokenizer.h). The negation cue table is this library's too,
// in negation_vocabulary.h.
//
// Thread safety: every function is pure.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace negrasp::text {

// ---- Folding ----

// The typographic right single quote U+2019 (’), and with `left_too` also U+2018 (‘), replaced
// by the ASCII apostrophe; every other byte unchanged.
std::string FoldTypographicApostrophes(std::string_view text, bool left_too = true);

// ---- Words ----

// What an ASCII apostrophe is to the word splitter.
enum class Apostrophes {
  kSeparate,  // a separator: "don't" -> "don", "t".
  kInner,     // inside a word only: "don't" -> "don't"; leading and trailing ones are dropped.
  kKeep,      // always a word character: "'handle'" -> "'handle'".
};

struct WordOptions {
  Apostrophes apostrophes = Apostrophes::kSeparate;
  bool non_ascii = false;  // bytes >= 0x80 are word characters.
};

// The lower-cased words of `text` in order; everything that is not a word character separates.
std::vector<std::string> LowerWords(std::string_view text, WordOptions options = {});

// ---- Hashing ----

// 64-bit FNV-1a (http://www.isthe.com/chongo/tech/comp/fnv/). kFnv1aSeed is the offset basis
// this project has always used: it is one digit short of the published basis
// (kFnv1aPublishedBasis), and the grounding head shipped in models/small stores fingerprints and
// hashes name features with it, so it stays. Pass kFnv1aPublishedBasis for standard FNV-1a.
inline constexpr uint64_t kFnv1aSeed = 1469598103934665603ull;
inline constexpr uint64_t kFnv1aPublishedBasis = 14695981039346656037ull;
inline constexpr uint64_t kFnv1aPrime = 1099511628211ull;

// Hash of `bytes`, continuing from `hash` (feed a long input in pieces by passing the last
// result). Inline, so the header-only common/random can hash names with it.
inline uint64_t Fnv1aBytes(const void* data, size_t size, uint64_t hash = kFnv1aSeed) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) {
    hash ^= p[i];
    hash *= kFnv1aPrime;
  }
  return hash;
}
inline uint64_t Fnv1a(std::string_view bytes, uint64_t hash = kFnv1aSeed) {
  return Fnv1aBytes(bytes.data(), bytes.size(), hash);
}

// `hash` as 16 lower-case hex digits ("00000000000000ff").
std::string HashHex(uint64_t hash);

}  // namespace negrasp::text
