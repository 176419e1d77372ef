#include "common/rpc/status_convert.h"

#include "common/status/field_error.h"
#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"
#include "gtest/gtest.h"

namespace negrasp::rpc {
namespace {

google::rpc::BadRequest BadRequestOf(const grpc::Status& status) {
  google::rpc::Status details;
  EXPECT_TRUE(details.ParseFromString(status.error_details()));
  EXPECT_EQ(details.code(), static_cast<int>(status.error_code()));
  EXPECT_EQ(details.message(), status.error_message());
  google::rpc::BadRequest bad_request;
  EXPECT_EQ(details.details_size(), 1);
  if (details.details_size() == 1) {
    EXPECT_EQ(details.details(0).type_url(), "type.googleapis.com/google.rpc.BadRequest");
    EXPECT_TRUE(details.details(0).UnpackTo(&bad_request));
  }
  return bad_request;
}

TEST(StatusConvertTest, CodeAndMessageCrossBothWays) {
  const absl::Status s = absl::UnavailableError("parser down");
  const grpc::Status g = ToGrpcStatus(s);
  EXPECT_EQ(g.error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_EQ(g.error_message(), "parser down");
  EXPECT_TRUE(g.error_details().empty()) << "no field, no details";
  EXPECT_EQ(FromGrpcStatus(g), s);
  EXPECT_TRUE(ToGrpcStatus(absl::OkStatus()).ok());
  EXPECT_TRUE(FromGrpcStatus(grpc::Status::OK).ok());
}

TEST(StatusConvertTest, NamedFieldBecomesABadRequestViolation) {
  const absl::Status s = status::InvalidField("steering.num_particles", "must be at most 256");
  EXPECT_EQ(s.message(), "steering.num_particles: must be at most 256");
  const grpc::Status g = ToGrpcStatus(s);
  EXPECT_EQ(g.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(g.error_message(), "steering.num_particles: must be at most 256");
  const google::rpc::BadRequest bad = BadRequestOf(g);
  ASSERT_EQ(bad.field_violations_size(), 1);
  EXPECT_EQ(bad.field_violations(0).field(), "steering.num_particles");
  EXPECT_EQ(bad.field_violations(0).description(), "must be at most 256");
}

TEST(StatusConvertTest, MessageInOtherWordsIsTheWholeDescription) {
  const grpc::Status g =
      ToGrpcStatus(status::InvalidFieldError("poses", "poses has 65 entries; at most 64"));
  const google::rpc::BadRequest bad = BadRequestOf(g);
  ASSERT_EQ(bad.field_violations_size(), 1);
  EXPECT_EQ(bad.field_violations(0).field(), "poses");
  EXPECT_EQ(bad.field_violations(0).description(), "poses has 65 entries; at most 64");
}

// A stage's violation survives the gateway: read back from the wire, annotated with the stage,
// and sent on with the stage-prefixed message and the same field.
TEST(StatusConvertTest, FieldSurvivesAStageHopAndAnnotate) {
  const grpc::Status from_stage = ToGrpcStatus(status::InvalidField("instruction", "empty"));
  const absl::Status read = FromGrpcStatus(from_stage);
  EXPECT_EQ(status::ViolatedField(read), "instruction");
  const absl::Status annotated = Annotate(read, "parse");
  EXPECT_EQ(annotated.message(), "parse: instruction: empty");
  EXPECT_EQ(annotated.code(), absl::StatusCode::kInvalidArgument);
  const google::rpc::BadRequest bad = BadRequestOf(ToGrpcStatus(annotated));
  ASSERT_EQ(bad.field_violations_size(), 1);
  EXPECT_EQ(bad.field_violations(0).field(), "instruction");
  EXPECT_EQ(bad.field_violations(0).description(), "empty");
}

TEST(StatusConvertTest, UnreadableDetailsKeepCodeAndMessage) {
  const absl::Status s =
      FromGrpcStatus(grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "bad", "\xff\xff"));
  EXPECT_EQ(s, absl::InvalidArgumentError("bad"));
  EXPECT_EQ(status::ViolatedField(s), "");
}

}  // namespace
}  // namespace negrasp::rpc
