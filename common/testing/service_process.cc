#include "common/testing/service_process.h"

#include <curl/curl.h>
#include <grpcpp/grpcpp.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "absl/strings/str_cat.h"
#include "grpc/health/v1/health.grpc.pb.h"

namespace negrasp::testing {

std::string BinaryPath(const std::string& name) {
  if (const char* dir = std::getenv("NEGRASP_BIN_DIR")) return absl::StrCat(dir, "/", name);
  char self[4096] = {0};
  const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  std::string path(self, n > 0 ? n : 0);
  return path.substr(0, path.rfind('/')) + "/../bin/" + name;
}

BinaryRun RunBinary(const std::string& name, const std::vector<std::string>& args,
                    bool capture_stderr) {
  // Through the shell, each argument in single quotes: tests pass no quotes of their own.
  std::string command = BinaryPath(name);
  for (const std::string& a : args) absl::StrAppend(&command, " '", a, "'");
  if (capture_stderr) command += " 2>&1";
  BinaryRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer;
  for (size_t n; (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) {
    run.output.append(buffer.data(), n);
  }
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

absl::StatusOr<std::unique_ptr<ServiceProcess>> ServiceProcess::Start(
    const std::string& binary, const std::vector<std::string>& args,
    std::chrono::milliseconds timeout) {
  const std::string path = BinaryPath(binary);
  if (access(path.c_str(), X_OK) != 0) {
    return absl::NotFoundError(absl::StrCat("no executable ", path));
  }
  char dir_template[] = "/tmp/negrasp-test-XXXXXX";
  const char* dir = mkdtemp(dir_template);
  if (dir == nullptr) return absl::InternalError("mkdtemp failed");
  const std::string port_file = absl::StrCat(dir, "/ports");
  auto process = std::unique_ptr<ServiceProcess>(new ServiceProcess());
  process->log_path_ = absl::StrCat(dir, "/", binary, ".log");

  std::vector<std::string> argv_strings = {
      path, "--listen=127.0.0.1:0", "--metrics_listen=127.0.0.1:0", "--port_file=" + port_file};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : argv_strings) argv.push_back(s.data());
  argv.push_back(nullptr);

  const pid_t pid = fork();
  if (pid < 0) return absl::InternalError("fork failed");
  if (pid == 0) {
    FILE* log = std::fopen(process->log_path_.c_str(), "w");
    if (log != nullptr) {
      dup2(fileno(log), STDOUT_FILENO);
      dup2(fileno(log), STDERR_FILENO);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  process->pid_ = pid;
  const auto give_up = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < give_up) {
    std::ifstream in(port_file);
    if (in) {
      std::string line;
      while (std::getline(in, line)) {
        if (line.rfind("grpc_port=", 0) == 0) process->grpc_port_ = std::stoi(line.substr(10));
        if (line.rfind("metrics_port=", 0) == 0) {
          process->metrics_port_ = std::stoi(line.substr(13));
        }
      }
      if (process->grpc_port_ > 0) return process;
    }
    if (!process->Running()) {
      return absl::InternalError(
          absl::StrCat(binary, " exited before listening; log:\n", process->ReadLog()));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return absl::DeadlineExceededError(
      absl::StrCat(binary, " did not listen in time; log:\n", process->ReadLog()));
}

ServiceProcess::~ServiceProcess() { Kill(); }

bool ServiceProcess::Running() const {
  if (pid_ <= 0 || exit_code_ >= 0) return false;
  int status = 0;
  const pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == 0) return true;
  if (r == pid_) {
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  return false;
}

absl::Status ServiceProcess::WaitServing(std::chrono::milliseconds timeout,
                                         const std::string& service) const {
  auto channel = grpc::CreateChannel(address(), grpc::InsecureChannelCredentials());
  auto stub = grpc::health::v1::Health::NewStub(channel);
  const auto give_up = std::chrono::steady_clock::now() + timeout;
  std::string last;
  while (std::chrono::steady_clock::now() < give_up) {
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(2));
    grpc::health::v1::HealthCheckRequest request;
    request.set_service(service);
    grpc::health::v1::HealthCheckResponse response;
    grpc::Status s = stub->Check(&ctx, request, &response);
    if (s.ok() && response.status() == grpc::health::v1::HealthCheckResponse::SERVING) {
      return absl::OkStatus();
    }
    last = s.ok() ? grpc::health::v1::HealthCheckResponse::ServingStatus_Name(response.status())
                  : s.error_message();
    if (!Running()) return absl::InternalError("process exited; log:\n" + ReadLog());
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return absl::DeadlineExceededError(absl::StrCat("not SERVING (", last, "); log:\n", ReadLog()));
}

int ServiceProcess::Terminate(std::chrono::milliseconds timeout) {
  if (!Running()) return exit_code_;
  kill(pid_, SIGTERM);
  const auto give_up = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < give_up) {
    if (!Running()) return exit_code_;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  Kill();
  return exit_code_;
}

void ServiceProcess::Kill() {
  if (!Running()) return;
  kill(pid_, SIGKILL);
  int status = 0;
  waitpid(pid_, &status, 0);
  exit_code_ = 128 + SIGKILL;
}

std::string ServiceProcess::ReadLog() const {
  std::ifstream in(log_path_);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

namespace {
size_t AppendBody(char* data, size_t size, size_t count, void* out) {
  static_cast<std::string*>(out)->append(data, size * count);
  return size * count;
}

// GET, or POST of *post_body; any HTTP status is a reply.
absl::StatusOr<HttpReply> Curl(const std::string& url, const std::string* post_body,
                               const std::vector<std::string>& headers) {
  CURL* curl = curl_easy_init();
  HttpReply reply;
  curl_slist* list = nullptr;
  for (const std::string& h : headers) list = curl_slist_append(list, h.c_str());
  curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
  curl_easy_setopt(curl, CURLOPT_HTTPHEADER, list);
  if (post_body != nullptr) {
    curl_easy_setopt(curl, CURLOPT_POSTFIELDS, post_body->data());
    curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE, static_cast<long>(post_body->size()));
  }
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, AppendBody);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &reply.body);
  curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, post_body != nullptr ? 300000L : 5000L);
  const CURLcode rc = curl_easy_perform(curl);
  long http = 0;
  curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &http);
  curl_easy_cleanup(curl);
  curl_slist_free_all(list);
  if (rc != CURLE_OK) return absl::UnavailableError(curl_easy_strerror(rc));
  reply.status = static_cast<int>(http);
  return reply;
}

}  // namespace

absl::StatusOr<std::string> HttpGet(const std::string& url) {
  absl::StatusOr<HttpReply> reply = Curl(url, nullptr, {});
  if (!reply.ok()) return reply.status();
  if (reply->status != 200) return absl::UnavailableError(absl::StrCat("HTTP ", reply->status));
  return reply->body;
}

absl::StatusOr<HttpReply> HttpPost(const std::string& url, const std::string& body,
                                   const std::vector<std::string>& headers) {
  return Curl(url, &body, headers);
}

}  // namespace negrasp::testing
