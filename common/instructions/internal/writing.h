#pragma once
// Helpers the instruction writers share (instructions.cc's template writer, family_writer.cc,
// neggrasp.cc): the seeded Rng, text assembly, reasons, object phrases and target choice.
// Internal to common/instructions; the public interface is instructions.h.

#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "common/instructions/instructions.h"
#include "common/random/random.h"

namespace negrasp::instructions::internal {

// Deterministic randomness: raw mt19937_64 draws, identical on every standard library.
class Rng {
 public:
  explicit Rng(uint64_t seed) : gen_(random::SplitMix64(seed)) {}
  int Uniform(size_t n) { return n <= 1 ? 0 : static_cast<int>(gen_() % n); }
  double Real() { return static_cast<double>(gen_() >> 11) * (1.0 / 9007199254740992.0); }
  bool Chance(double p) { return Real() < p; }
  template <typename T>
  const T& Pick(const std::vector<T>& v) {
    return v[Uniform(v.size())];
  }
  uint64_t Next() { return gen_(); }

 private:
  std::mt19937_64 gen_;
};

std::string Replace(std::string text, const std::string& key, const std::string& value);
std::string Capitalize(std::string s);
// "a", "a and b", "a, b and c".
std::string JoinAnd(const std::vector<std::string>& items);
// Lower-cased words: letters, digits and inner apostrophes.
std::vector<std::string> Words(std::string_view text);
bool ContainsSequence(const std::vector<std::string>& words, const std::vector<std::string>& seq);
// Clauses of a sentence (split at , ; : . ! ? and dashes).
std::vector<std::string> Clauses(std::string_view text);

// Reasons to avoid a part, keyed by the part's display word (and category where it matters).
std::vector<std::string> ReasonsFor(const std::string& category, const std::string& part_name);
// Scissors, eyeglasses and headphones are plural nouns: "hold them", "their handles".
bool PluralCategory(const std::string& category);
std::string FixPronouns(const std::string& category, const std::string& text);
std::string ObjectPhrase(const std::string& category, Rng* rng);
std::string IntentTail(const std::string& intent, Rng* rng);
// Target parts of a grasp: touched parts other than `exclude`, most-touched (by links) first,
// at most two.
std::vector<int> TargetParts(const GraspFacts& facts, int exclude);
std::string ChooseMention(const std::string& category, const std::string& part_name, Rng* rng);

}  // namespace negrasp::instructions::internal
