#pragma once
// Part-name text handling for grounding (paper Sec. 3.2): turns a vocabulary name as the parser
// emits it ("mug_handle"), a display name ("handle"), a synonym ("pouring spout") or a person's
// phrase ("the coffee mug's handle") into the words that name the part, and those words into the
// hashed sparse features the learned name encoder embeds. Also the name matching of the `labels`
// backend, which pairs an object's own part names with the request's vocabulary.
//
//   PartWords("mug_handle", "mug")            == {"handle"}
//   PartWords("the handle of the coffee mug", "mug") == {"handle"}
//   NameFeatureBuckets("mug_handle", "mug", 8192)  -> bucket ids of word, trigram and
//                                                     category-crossed features
//
// The object noun is stripped only from the front or the back of a name ("lotion_pump" keeps
// "pump", since nothing else would remain), so the same part named with or without its object
// gives the same words. Torch-free and cheap; thread-safe (pure functions).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace negrasp::grounding {

// Lower-cased words of `text`: runs of letters and digits; everything else separates
// ("Mug-Handle's" -> {"mug", "handle", "s"}).
std::vector<std::string> Words(std::string_view text);

// The ontology category a request is about: `category` when the ontology knows it (name, display
// or alias), else the category whose noun or name prefixes most of `vocabulary`; "" when none.
std::string ResolveCategory(std::string_view category, const std::vector<std::string>& vocabulary);

// Words naming the part: stop words ("the", "of", "a", possessive "s", "part") dropped, then
// words of the category (its name, display, noun and aliases) stripped from the front and back,
// keeping at least the last word. `category` is an ontology category name or "".
std::vector<std::string> PartWords(std::string_view name, std::string_view category);

// Feature buckets of a name for the learned name encoder, in [0, num_buckets): each part word,
// each adjacent word pair, character trigrams of each word padded with '#', and each word
// crossed with the category (so "body" of a drill and of a mug may differ). Deterministic
// (FNV-1a 64 hashing), the same on every machine.
std::vector<int64_t> NameFeatureBuckets(std::string_view name, std::string_view category,
                                        int num_buckets);

// The same features with their kind (training drops whole-word kinds at random so that the
// character trigrams alone still name the part, which is what carries an unseen word).
enum class FeatureKind { kWord, kCategoryWord, kWordPair, kTrigram };
struct NameFeature {
  int64_t bucket = 0;
  FeatureKind kind = FeatureKind::kWord;
};
std::vector<NameFeature> NameFeatures(std::string_view name, std::string_view category,
                                      int num_buckets);

// Index of the ontology part of `category` that `name` denotes: its snake_case name, its display
// or one of its synonyms, with or without the object noun (compared on PartWords); -1 when
// none or `category` is unknown. Ambiguous synonyms resolve to the first part listing them.
int OntologyPartIndex(std::string_view name, std::string_view category);

// True when names `a` and `b` denote the same part of `category`: the same ontology part, or
// the same PartWords.
bool SameName(std::string_view a, std::string_view b, std::string_view category);

// ---- Name variation for training and its held-out test ----

// Names a person or parser may use for part `part` of `category` (an ontology category name):
// the parser's "{noun}_{part}", the display name, each synonym, each with and without the
// object noun, display name or an alias. Excludes every name whose PartWords equal those of
// HeldOutName(category, part), so that name is never seen in training.
std::vector<std::string> TrainingNames(std::string_view category, int part);

// A name variant kept out of training: the display name with its last word's number switched
// ("handle" -> "handles", "blades" -> "blade", "body" -> "bodies"), after the category's first
// alias ("coffee mug handles"). "" for an unknown category or part.
std::string HeldOutName(std::string_view category, int part);

}  // namespace negrasp::grounding
