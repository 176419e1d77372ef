#pragma once
// ParserService: the gRPC edge of the instruction parser (negrasp.v1.InstructionParser). It
// admits the call through the host, hands the request to InstructionParser with the caller's
// deadline, and converts the answer (absl::Status → grpc::Status in one place, ToGrpcStatus).
//
//   ParserService service(&host);
//   host.AddService(&service, "negrasp.v1.InstructionParser");
//   host.Start();                    // health NOT_SERVING
//   service.SetParser(parser.get()); // once loaded
//   host.SetServing(true);
//
// Until SetParser, Parse answers UNAVAILABLE ("parser: still loading").

#include <atomic>

#include "common/rpc/server.h"
#include "negrasp/v1/parser.grpc.pb.h"
#include "services/parser/instruction_parser.h"

namespace negrasp::parser {

// Copies a ParseResult into the wire message.
void ToProto(const ParseResult& result, negrasp::v1::ParseResponse* response);

class ParserService final : public negrasp::v1::InstructionParser::Service {
 public:
  // `host` may be null (no admission control, e.g. in-process tests).
  explicit ParserService(rpc::ServiceHost* host) : host_(host) {}

  // REQUIRES: `parser` outlives the service.
  void SetParser(InstructionParser* parser) { parser_.store(parser); }

  grpc::Status Parse(grpc::ServerContext* context, const negrasp::v1::ParseRequest* request,
                     negrasp::v1::ParseResponse* response) override;

 private:
  rpc::ServiceHost* const host_;
  std::atomic<InstructionParser*> parser_{nullptr};
};

}  // namespace negrasp::parser
