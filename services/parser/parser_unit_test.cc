// Unit tests of the parser's small parts: input validation, reply validation, negation cues,
// the prompt and schema, the circuit breaker, the LRU cache and the temperature schedule.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "absl/strings/match.h"
#include "services/parser/circuit_breaker.h"
#include "services/parser/input_validation.h"
#include "services/parser/llm_parser.h"
#include "services/parser/lru_cache.h"
#include "services/parser/negation_cues.h"
#include "services/parser/prompts.h"
#include "services/parser/reply_validator.h"
#include "services/parser/rule_parser.h"

namespace negrasp::parser {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

TEST(InputValidationTest, LimitsAndControlCharacters) {
  EXPECT_TRUE(ValidateParseInput("mug", "Grasp the mug.").ok());
  EXPECT_TRUE(ValidateParseInput("mug", std::string(1000, 'a')).ok());
  EXPECT_TRUE(ValidateParseInput(std::string(64, 'c'), "x").ok());
  EXPECT_TRUE(ValidateParseInput("mug", "Tasse – ne touchez pas l’anse").ok());  // UTF-8 text.
  // 1000 code points of two bytes each is still within the limit.
  std::string accents;
  for (int i = 0; i < 1000; ++i) accents += "\xC3\xA9";
  EXPECT_TRUE(ValidateParseInput("mug", accents).ok());

  const auto message = [](std::string_view c, std::string_view i, std::string_view b = "") {
    const absl::Status s = ValidateParseInput(c, i, b);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
    return std::string(s.message());
  };
  EXPECT_EQ(message("mug", std::string(1001, 'a')),
            "instruction: longer than 1000 characters (got 1001)");
  EXPECT_EQ(message(std::string(65, 'c'), "x"), "category: longer than 64 characters (got 65)");
  EXPECT_THAT(message("mug", "a\tb"), StartsWith("instruction: control character U+0009"));
  EXPECT_THAT(message("mug", "a\x7f"), StartsWith("instruction: control character U+007F"));
  EXPECT_THAT(message("mug", "a\xC2\x85"), StartsWith("instruction: control character U+0085"));
  EXPECT_THAT(message("m\nug", "x"), StartsWith("category: control character"));
  EXPECT_THAT(message("mug", "bad \xFF byte"), StartsWith("instruction: not valid UTF-8"));
  EXPECT_EQ(message("", "x"), "category: must not be empty");
  EXPECT_EQ(message("mug", "  "), "instruction: must not be empty");
  EXPECT_THAT(message("mug", "x", "gpt"), StartsWith("backend: must be"));
}

TEST(NegationCueTest, FindsCuesOnWordBoundaries) {
  EXPECT_EQ(FindNegationCue("Grasp the mug by the body."), "");
  EXPECT_EQ(FindNegationCue("Hold the knot, note the notch."), "");
  EXPECT_EQ(FindNegationCue("Grasp it but avoid the handle."), "avoid");
  EXPECT_EQ(FindNegationCue("Do NOT touch it"), "do not");
  EXPECT_EQ(FindNegationCue("Don’t touch it"), "don't");
  EXPECT_EQ(FindNegationCue("You shouldn't grab it"), "shouldn't");
  EXPECT_EQ(FindNegationCue("Leave the lid alone"), "leave ... alone");
  EXPECT_EQ(FindNegationCue("The spout is off-limits"), "off limits");
  EXPECT_EQ(FindNegationCue("Steer clear of the blade"), "clear of");
}

TEST(SnakeCaseTest, NamesAndRepeatedWords) {
  EXPECT_TRUE(IsSnakeCase("mug_handle"));
  EXPECT_TRUE(IsSnakeCase("zipper"));
  EXPECT_TRUE(IsSnakeCase("left_ear_cup2"));
  EXPECT_FALSE(IsSnakeCase("Mug_handle"));
  EXPECT_FALSE(IsSnakeCase("mug handle"));
  EXPECT_FALSE(IsSnakeCase("mug__handle"));
  EXPECT_FALSE(IsSnakeCase("_mug"));
  EXPECT_FALSE(IsSnakeCase("mug_"));
  EXPECT_FALSE(IsSnakeCase("mug-handle"));
  EXPECT_EQ(RepeatedWord("hair_dryer_dryer_nozzle"), "dryer");
  EXPECT_EQ(RepeatedWord("pump_pump_head"), "pump");
  EXPECT_EQ(RepeatedWord("dryer_nozzle"), "");
}

class ReplyValidatorTest : public ::testing::Test {
 protected:
  std::string Reason(const std::string& content, const std::string& instruction =
                                                     "Grasp the mug by the body, not the handle.") {
    ReplyContext ctx{"mug", instruction, {"mug_body", "mug_handle"}, &rules_};
    std::string reason;
    auto r = ValidateReply(content, ctx, &reason);
    if (r.ok()) return "ok";
    EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
    return reason;
  }
  RuleParser rules_;
};

TEST_F(ReplyValidatorTest, EveryReason) {
  const std::string ok_parts =
      R"([{"name":"mug_body","forbidden":false},{"name":"mug_handle","forbidden":true}])";
  EXPECT_EQ(
      Reason(R"({"positive_instruction":"Grasp the mug by the body.","parts":)" + ok_parts + "}"),
      "ok");
  EXPECT_EQ(Reason("{oops"), "invalid_json");
  EXPECT_EQ(Reason("[1,2]"), "schema");
  EXPECT_EQ(Reason(R"({"positive_instruction":"x","parts":[],"extra":1})"), "schema");
  EXPECT_EQ(Reason(R"({"positive_instruction":"x","parts":[]})"), "schema");
  EXPECT_EQ(Reason(R"({"positive_instruction":"x","parts":[{"name":"mug_body"}]})"), "schema");
  EXPECT_EQ(
      Reason(R"({"positive_instruction":"x","parts":[{"name":"Mug Body","forbidden":false}]})"),
      "not_snake_case");
  EXPECT_EQ(
      Reason(R"({"positive_instruction":"x","parts":[{"name":"mug_mug_body","forbidden":false}]})"),
      "repeated_word");
  EXPECT_EQ(Reason(R"({"positive_instruction":"x","parts":[{"name":"mug_body","forbidden":false},)"
                   R"({"name":"mug_body","forbidden":true}]})"),
            "duplicate_part");
  EXPECT_EQ(Reason(R"({"positive_instruction":"x","parts":[{"name":"mug_rim","forbidden":true}]})"),
            "unknown_part");
  EXPECT_EQ(Reason(R"({"positive_instruction":" ","parts":)" + ok_parts + "}"), "empty_rewrite");
  EXPECT_EQ(Reason(R"({"positive_instruction":"Grasp the body, not the handle.","parts":)" +
                   ok_parts + "}"),
            "negation_in_rewrite");
  EXPECT_EQ(
      Reason(R"({"positive_instruction":"Grasp the mug by the body.","parts":[)"
             R"({"name":"mug_body","forbidden":true},{"name":"mug_handle","forbidden":true}]})"),
      "forbidden_target");
}

TEST_F(ReplyValidatorTest, ANegationIsNeverDroppedSilently) {
  const std::string none =
      R"([{"name":"mug_body","forbidden":false},{"name":"mug_handle","forbidden":false}])";
  // The cue finder sees "never": nothing forbidden and nothing unresolved is a drop.
  EXPECT_EQ(Reason(R"({"positive_instruction":"Grasp the mug by the body.","parts":)" + none + "}",
                   "Grasp the mug by the body but never touch the handle."),
            "negation_dropped");
  // Listed as unresolved, it is reported, not dropped.
  EXPECT_EQ(Reason(R"({"positive_instruction":"Hold the mug by its body.","parts":)" + none +
                       R"(,"unresolved":[{"phrase":"do not press the trigger",)"
                       R"("reason":"unknown_part","part":"trigger"}]})",
                   "Hold the mug by its body and do not press the trigger."),
            "ok");
  // A negated outcome forbids nothing, for the rules too.
  EXPECT_EQ(Reason(R"({"positive_instruction":"Grab the mug by the handle.","parts":)" + none + "}",
                   "Grab the mug by the handle and avoid dropping it."),
            "ok");
  // An unresolved entry with a reason outside the three.
  EXPECT_EQ(Reason(R"({"positive_instruction":"Hold the mug by its body.","parts":)" + none +
                       R"(,"unresolved":[{"phrase":"x","reason":"unsure","part":""}]})",
                   "Hold the mug by its body and do not press the trigger."),
            "schema");
}

TEST_F(ReplyValidatorTest, UnknownCategoryForbiddenPartMustBeNamed) {
  ReplyContext ctx{"backpack", "Hold the strap, never the zipper.", {}, &rules_};
  std::string reason;
  EXPECT_TRUE(ValidateReply(R"({"positive_instruction":"Hold the strap.","parts":[)"
                            R"({"name":"shoulder_strap","forbidden":false},)"
                            R"({"name":"zipper","forbidden":true}]})",
                            ctx, &reason)
                  .ok());
  auto bad = ValidateReply(R"({"positive_instruction":"Hold the strap.","parts":[)"
                           R"({"name":"backpack_pocket","forbidden":true}]})",
                           ctx, &reason);
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(reason, "forbidden_unnamed");
}

TEST(PromptTest, UserTemplateAndSchema) {
  EXPECT_EQ(UserMessage("mug", "Grasp the mug."),
            "Object category: mug\nInstruction: \"Grasp the mug.\"");
  EXPECT_EQ(UserMessage("mug", R"(say "hi" \ now)"),
            "Object category: mug\nInstruction: \"say \\\"hi\\\" \\\\ now\"");
  EXPECT_THAT(SystemPrompt(), StartsWith("You are the instruction parser"));
  EXPECT_THAT(SystemPrompt(), HasSubstr("CRITICAL: a part mentioned as WHERE TO GRASP"));
  EXPECT_TRUE(absl::EndsWith(SystemPrompt(), "No prose, no markdown fences."));
  EXPECT_THAT(FewShotAssistant(), HasSubstr(R"({"name":"teapot_spout","forbidden":true})"));
  const nlohmann::json known = ReplySchema({"mug_body", "mug_handle"});
  EXPECT_EQ(known["properties"]["parts"]["items"]["properties"]["name"]["enum"].size(), 2u);
  const nlohmann::json open = ReplySchema({});
  EXPECT_TRUE(open["properties"]["parts"]["items"]["properties"]["name"].contains("pattern"));
  EXPECT_EQ(open["additionalProperties"], false);
}

TEST(CircuitBreakerTest, OpensHalfOpensAndCloses) {
  absl::Time now = absl::FromUnixSeconds(100);
  CircuitBreaker breaker({2, absl::Seconds(10), [&] { return now; }});
  EXPECT_TRUE(breaker.Allow());
  breaker.RecordFailure();
  EXPECT_EQ(breaker.state(), CircuitBreaker::State::kClosed);
  breaker.RecordSuccess();  // a success resets the count.
  breaker.RecordFailure();
  EXPECT_EQ(breaker.state(), CircuitBreaker::State::kClosed);
  breaker.RecordFailure();
  EXPECT_EQ(breaker.state(), CircuitBreaker::State::kOpen);
  EXPECT_FALSE(breaker.Allow());
  now += absl::Seconds(9);
  EXPECT_FALSE(breaker.Allow());
  now += absl::Seconds(2);
  EXPECT_EQ(breaker.state(), CircuitBreaker::State::kHalfOpen);
  EXPECT_TRUE(breaker.Allow());   // the probe.
  EXPECT_FALSE(breaker.Allow());  // only one probe at a time.
  breaker.RecordFailure();
  EXPECT_EQ(breaker.state(), CircuitBreaker::State::kOpen);
  now += absl::Seconds(11);
  EXPECT_TRUE(breaker.Allow());
  breaker.RecordSuccess();
  EXPECT_EQ(breaker.state(), CircuitBreaker::State::kClosed);
  EXPECT_TRUE(breaker.Allow());
  EXPECT_STREQ(StateName(CircuitBreaker::State::kHalfOpen), "half_open");
}

TEST(LruCacheTest, EvictsTheLeastRecentlyUsed) {
  LruCache<std::string, int> cache(2);
  cache.Put("a", 1);
  cache.Put("b", 2);
  EXPECT_EQ(cache.Get("a"), 1);  // refreshes a.
  cache.Put("c", 3);             // evicts b.
  EXPECT_FALSE(cache.Get("b").has_value());
  EXPECT_EQ(cache.Get("a"), 1);
  EXPECT_EQ(cache.Get("c"), 3);
  cache.Put("a", 10);
  EXPECT_EQ(cache.Get("a"), 10);
  EXPECT_EQ(cache.size(), 2u);
  LruCache<std::string, int> off(0);
  off.Put("a", 1);
  EXPECT_FALSE(off.Get("a").has_value());
}

TEST(TemperatureTest, DecreasesToZero) {
  EXPECT_DOUBLE_EQ(LlmParser::Temperature(0.6, 0, 3), 0.6);
  EXPECT_DOUBLE_EQ(LlmParser::Temperature(0.6, 1, 3), 0.3);
  EXPECT_DOUBLE_EQ(LlmParser::Temperature(0.6, 2, 3), 0.0);
  EXPECT_DOUBLE_EQ(LlmParser::Temperature(0.5, 0, 1), 0.5);
}

TEST(ChatClientTest, RejectsABadUrlAndFlavor) {
  EXPECT_EQ(ChatClient::Create({"ftp://x", "m", "", LlmFlavor::kOpenAi}).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(ParseLlmFlavor("gpt").status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(*ParseLlmFlavor("ollama"), LlmFlavor::kOllama);
}

TEST(ApiKeyTest, FileWinsOverTheEnvironment) {
  setenv("NEGRASP_UNIT_TEST_KEY", "  sk-env \n", 1);
  EXPECT_EQ(*LoadApiKey("NEGRASP_UNIT_TEST_KEY", ""), "sk-env");
  EXPECT_EQ(*LoadApiKey("NEGRASP_UNIT_TEST_KEY_UNSET", ""), "");
  const std::string path = ::testing::TempDir() + "/parser_api_key";
  {
    std::ofstream out(path);
    out << "sk-file\n";
  }
  EXPECT_EQ(*LoadApiKey("NEGRASP_UNIT_TEST_KEY", path), "sk-file");
  EXPECT_EQ(LoadApiKey("NEGRASP_UNIT_TEST_KEY", path + ".missing").status().code(),
            absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace negrasp::parser
