#include "common/grounding/names.h"

#include <algorithm>
#include <map>
#include <set>

#include "common/ontology/ontology.h"
#include "common/text/text.h"

namespace negrasp::grounding {
namespace {

bool IsStopWord(const std::string& w) {
  static const std::set<std::string>* const kStop = new std::set<std::string>{
      "the", "a", "an", "of", "its", "s", "part", "on", "at", "this", "that", "object's"};
  return kStop->count(w) > 0;
}

// Every phrase naming the object of `category` itself (its name, display, noun, aliases), as
// words without stop words, longest first.
std::vector<std::vector<std::string>> ObjectPhrases(const ontology::CategorySpec& spec) {
  std::vector<std::vector<std::string>> out;
  auto add = [&out](std::string_view text) {
    std::vector<std::string> words;
    for (std::string& w : Words(text)) {
      if (!IsStopWord(w)) words.push_back(std::move(w));
    }
    if (!words.empty()) out.push_back(std::move(words));
  };
  add(spec.name);
  add(spec.display);
  add(spec.noun);
  for (const std::string& alias : spec.aliases) add(alias);
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return out;
}

}  // namespace

std::vector<std::string> Words(std::string_view text) { return text::LowerWords(text); }

std::string ResolveCategory(std::string_view category, const std::vector<std::string>& vocabulary) {
  if (const ontology::CategorySpec* spec = ontology::FindCategory(category)) return spec->name;
  // Vote by name prefix: "{noun}_{part}" (the parser appendix's naming rule).
  std::map<std::string, int> votes;
  for (const std::string& name : vocabulary) {
    const std::string norm = ontology::NormalizeName(name);
    const ontology::CategorySpec* best = nullptr;
    size_t best_len = 0;
    for (const ontology::CategorySpec& c : ontology::Categories()) {
      for (const std::string& prefix : {c.noun, c.name}) {
        const std::string p = prefix + "_";
        if (norm.rfind(p, 0) == 0 && p.size() > best_len) {
          best = &c;
          best_len = p.size();
        }
      }
    }
    if (best != nullptr) ++votes[best->name];
  }
  std::string winner;
  int most = 0;
  for (const auto& [name, n] : votes) {
    if (n > most) {
      most = n;
      winner = name;
    }
  }
  return winner;
}

std::vector<std::string> PartWords(std::string_view name, std::string_view category) {
  std::vector<std::string> words;
  for (std::string& w : Words(name)) {
    if (!IsStopWord(w)) words.push_back(std::move(w));
  }
  if (words.empty()) return Words(name);
  const ontology::CategorySpec* spec = ontology::FindCategory(category);
  if (spec == nullptr) return words;
  // Whole object phrases come off the front and the back ("coffee mug handle", "handle of the
  // coffee mug"); single words of an alias do not ("cup with a handle" must not eat "handle").
  const std::vector<std::vector<std::string>> phrases = ObjectPhrases(*spec);
  size_t begin = 0, end = words.size();
  auto strip = [&](bool front) {
    for (const auto& phrase : phrases) {
      if (phrase.size() >= end - begin) continue;  // keep at least one word
      const size_t at = front ? begin : end - phrase.size();
      if (std::equal(phrase.begin(), phrase.end(), words.begin() + at)) {
        if (front) {
          begin += phrase.size();
        } else {
          end -= phrase.size();
        }
        return true;
      }
    }
    return false;
  };
  while (strip(true)) {
  }
  while (strip(false)) {
  }
  return std::vector<std::string>(words.begin() + begin, words.begin() + end);
}

std::vector<NameFeature> NameFeatures(std::string_view name, std::string_view category,
                                      int num_buckets) {
  const std::vector<std::string> words = PartWords(name, category);
  std::vector<NameFeature> out;
  auto add = [&out, num_buckets](const std::string& text, FeatureKind kind) {
    out.push_back(
        {static_cast<int64_t>(text::Fnv1a(text) % static_cast<uint64_t>(num_buckets)), kind});
  };
  for (size_t i = 0; i < words.size(); ++i) {
    add("w:" + words[i], FeatureKind::kWord);
    add("c:" + std::string(category) + "|" + words[i], FeatureKind::kCategoryWord);
    if (i + 1 < words.size()) add("b:" + words[i] + "_" + words[i + 1], FeatureKind::kWordPair);
    const std::string padded = "#" + words[i] + "#";
    for (size_t k = 0; k + 3 <= padded.size(); ++k) {
      add("t:" + padded.substr(k, 3), FeatureKind::kTrigram);
    }
  }
  return out;
}

std::vector<int64_t> NameFeatureBuckets(std::string_view name, std::string_view category,
                                        int num_buckets) {
  std::vector<int64_t> out;
  for (const NameFeature& f : NameFeatures(name, category, num_buckets)) out.push_back(f.bucket);
  return out;
}

int OntologyPartIndex(std::string_view name, std::string_view category) {
  const ontology::CategorySpec* spec = ontology::FindCategory(category);
  if (spec == nullptr) return -1;
  const std::string norm = ontology::NormalizeName(name);
  for (size_t i = 0; i < spec->parts.size(); ++i) {
    if (spec->parts[i].name == norm) return static_cast<int>(i);
  }
  const std::vector<std::string> words = PartWords(name, spec->name);
  for (size_t i = 0; i < spec->parts.size(); ++i) {
    if (PartWords(spec->parts[i].name, spec->name) == words) return static_cast<int>(i);
  }
  for (size_t i = 0; i < spec->parts.size(); ++i) {
    for (const std::string& syn : spec->parts[i].synonyms) {
      if (PartWords(syn, spec->name) == words) return static_cast<int>(i);
    }
  }
  return -1;
}

bool SameName(std::string_view a, std::string_view b, std::string_view category) {
  const int pa = OntologyPartIndex(a, category);
  if (pa >= 0 && pa == OntologyPartIndex(b, category)) return true;
  return PartWords(a, category) == PartWords(b, category);
}

namespace {

std::string SwitchNumber(const std::string& word) {
  auto ends = [&word](const std::string& suffix) {
    return word.size() > suffix.size() &&
           word.compare(word.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  auto vowel = [](char c) { return std::string("aeiou").find(c) != std::string::npos; };
  if (ends("ies")) return word.substr(0, word.size() - 3) + "y";
  if (ends("s") && !ends("ss")) return word.substr(0, word.size() - 1);
  if (ends("y") && !vowel(word[word.size() - 2])) return word.substr(0, word.size() - 1) + "ies";
  if (ends("sh") || ends("ch") || ends("x") || ends("ss")) return word + "es";
  return word + "s";
}

}  // namespace

std::string HeldOutName(std::string_view category, int part) {
  const ontology::CategorySpec* spec = ontology::FindCategory(category);
  if (spec == nullptr || part < 0 || part >= static_cast<int>(spec->parts.size())) return "";
  std::vector<std::string> words = Words(spec->parts[part].display);
  if (words.empty()) return "";
  words.back() = SwitchNumber(words.back());
  std::string out = spec->aliases.empty() ? spec->display : spec->aliases.front();
  for (const std::string& w : words) out += " " + w;
  return out;
}

std::vector<std::string> TrainingNames(std::string_view category, int part) {
  const ontology::CategorySpec* spec = ontology::FindCategory(category);
  if (spec == nullptr || part < 0 || part >= static_cast<int>(spec->parts.size())) return {};
  const ontology::PartSpec& p = spec->parts[part];
  const std::vector<std::string> held_out = PartWords(HeldOutName(spec->name, part), spec->name);
  std::vector<std::string> candidates = {p.name};
  for (const std::string& syn : p.synonyms) {
    candidates.push_back(syn);
    candidates.push_back(spec->noun + "_" + ontology::NormalizeName(syn));
    candidates.push_back(spec->display + " " + syn);
    candidates.push_back("the " + syn + " of the " + spec->display);
    for (const std::string& alias : spec->aliases) candidates.push_back(alias + " " + syn);
  }
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const std::string& c : candidates) {
    if (PartWords(c, spec->name) == held_out) continue;
    if (seen.insert(c).second) out.push_back(c);
  }
  return out;
}

}  // namespace negrasp::grounding
