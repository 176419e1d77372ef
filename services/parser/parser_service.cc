#include "services/parser/parser_service.h"

#include <grpcpp/grpcpp.h>

#include <chrono>

#include "absl/time/time.h"
#include "common/rpc/status_convert.h"

namespace negrasp::parser {

void ToProto(const ParseResult& r, negrasp::v1::ParseResponse* response) {
  response->set_positive_instruction(r.positive_instruction);
  for (const PartFlag& p : r.parts) {
    negrasp::v1::PartEntry* e = response->add_parts();
    e->set_name(p.name);
    e->set_forbidden(p.forbidden);
  }
  response->set_forbidden_part(r.forbidden_part);
  response->set_prompt_a(r.prompt_a);
  response->set_prompt_b(r.prompt_b);
  response->set_backend(r.backend);
  response->set_attempts(r.attempts);
  response->set_fell_back(r.fell_back);
  response->set_fallback_reason(r.fallback_reason);
  for (const UnresolvedNegation& u : r.unresolved) {
    negrasp::v1::UnresolvedNegation* e = response->add_unresolved();
    e->set_phrase(u.phrase);
    e->set_reason(u.reason);
    e->set_part(u.part);
  }
}

grpc::Status ParserService::Parse(grpc::ServerContext* context,
                                  const negrasp::v1::ParseRequest* request,
                                  negrasp::v1::ParseResponse* response) {
  rpc::ServiceHost::Ticket ticket;
  if (host_ != nullptr) {
    absl::Status admitted = host_->Admit(context, &ticket);
    if (!admitted.ok()) return rpc::ToGrpcStatus(admitted);
  }
  InstructionParser* parser = parser_.load();
  if (parser == nullptr) {
    return grpc::Status(grpc::StatusCode::UNAVAILABLE, "parser: still loading");
  }
  absl::Time deadline = absl::InfiniteFuture();
  const auto d = context->deadline();
  if (d != std::chrono::system_clock::time_point::max()) deadline = absl::FromChrono(d);
  absl::StatusOr<ParseResult> result =
      parser->Parse(request->category(), request->instruction(), request->backend(), deadline);
  if (!result.ok()) return rpc::ToGrpcStatus(result.status());
  ToProto(*result, response);
  return grpc::Status::OK;
}

}  // namespace negrasp::parser
