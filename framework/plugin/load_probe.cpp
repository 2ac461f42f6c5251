// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/plugin/load_probe.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <variant>

#include "framework/plugin/plugin_library.h"

namespace avm::plugin {
namespace {

std::string signal_name(int sig) {
  const char* abbrev = ::sigabbrev_np(sig);
  return abbrev != nullptr ? std::string("SIG") + abbrev : "signal " + std::to_string(sig);
}

void write_all(int fd, const std::string& text) {
  const char* p = text.data();
  size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n <= 0) {
      return;
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
}

void probe_in_child(const std::string& path, const ProbeOptions& options, int fd);

// Child side: 'L' once loaded, then one byte of verdict ('O' ok, 'R' refused) and the reason.
[[noreturn]] void run_child(const std::string& path, const ProbeOptions& options, int fd) {
  const int devnull = ::open("/dev/null", O_WRONLY);
  if (devnull >= 0) {
    ::dup2(devnull, STDOUT_FILENO);
    ::dup2(devnull, STDERR_FILENO);
  }
  try {
    probe_in_child(path, options, fd);
  } catch (const std::exception& e) {
    // Only a static initializer can get here (through dlopen); in the host process the same
    // exception would leave the dynamic loader in an unknown state, hence the child.
    write_all(
        fd, std::string("R") + "exception thrown during load (a static initializer?): " + e.what());
  } catch (...) {
    write_all(fd, "Rexception thrown during load (a static initializer?)");
  }
  ::_exit(0);
}

void probe_in_child(const std::string& path, const ProbeOptions& options, int fd) {
  std::string answer;
  auto loaded = load_plugin_library(path);
  if (auto* refusal = std::get_if<std::string>(&loaded)) {
    answer = "R" + *refusal;
  } else {
    write_all(fd, "L");
    answer = "O";
    const auto& library = std::get<PluginLibrary>(loaded);
    // A plugin that needs a file (a dataset folder) cannot be created with defaults: a failure
    // is a refusal only when every path parameter has a default.
    if (options.create_with_defaults) {
      avm_param_set no_params{};
      avm_create_args args{};
      args.struct_size = sizeof args;
      args.api_minor = AVM_ABI_MINOR;
      args.params = &no_params;
      args.thread_budget = 1;
      args.instance_name = "probe";
      args.rig = options.rig ? options.rig->view() : nullptr;
      avm_instance* instance = nullptr;
      avm_error error{};
      const avm_status status = library.table().create(&args, &instance, &error);
      if (status != AVM_OK && !required_path_parameter(library.info()).empty()) {
        // Created only with its file; not a fault of the library.
      } else if (status != AVM_OK) {
        answer = std::string("R") +
                 (status == AVM_ERROR_EXCEPTION ? "exception inside the plugin during create: "
                                                : "create with default parameters failed: ") +
                 error.message;
      } else if (instance != nullptr) {
        library.table().destroy(instance);
      }
    }
  }
  write_all(fd, answer);
}

}  // namespace

ProbeResult probe_library_in_child(const std::string& path, const ProbeOptions& options) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    return {false, std::string("cannot probe: pipe failed: ") + std::strerror(errno)};
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return {false, std::string("cannot probe: fork failed: ") + std::strerror(errno)};
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(path, options, fds[1]);
  }
  ::close(fds[1]);

  std::string answer;
  bool hung = false;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(options.timeout_ms);
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      hung = true;
      break;
    }
    pollfd pfd{fds[0], POLLIN, 0};
    const int ready = ::poll(&pfd, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) {
      continue;
    }
    if (ready <= 0) {
      hung = ready == 0;
      break;
    }
    char buffer[4096];
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n <= 0) {
      break;
    }
    answer.append(buffer, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  if (hung) {
    ::kill(pid, SIGKILL);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }

  if (hung) {
    return {false, "hung during load (no answer within " + std::to_string(options.timeout_ms) +
                       " ms; killed)"};
  }
  const bool loaded = !answer.empty() && answer[0] == 'L';
  if (loaded) {
    answer.erase(0, 1);
  }
  const char* stage = loaded ? "during create with default parameters" : "during load";
  if (WIFSIGNALED(status)) {
    return {false, std::string("crashed ") + stage + " (" + signal_name(WTERMSIG(status)) + ")"};
  }
  if (answer.empty()) {
    return {false,
            std::string("exited ") + stage + " with status " + std::to_string(WEXITSTATUS(status))};
  }
  if (answer[0] == 'O') {
    return {true, ""};
  }
  return {false, answer.substr(1)};
}

}  // namespace avm::plugin
