#include "io/interruption.h"

#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <stdexcept>

namespace bumpwave {
namespace {

// Fixed storage: a handler may not allocate.
constexpr int max_open = 16;
char open_temporaries[max_open][4096];
volatile std::sig_atomic_t in_use[max_open];
volatile std::sig_atomic_t deferred = 0, received = 0;

extern "C" void on_interruption(int signal) {
  for (int i = 0; i < max_open; ++i)
    if (in_use[i]) ::unlink(open_temporaries[i]);
  if (deferred) {
    received = signal;
    return;
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void install_handler() {
  static const bool installed = [] {
    struct sigaction action {};
    action.sa_handler = on_interruption;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, nullptr);
    ::sigaction(SIGTERM, &action, nullptr);
    return true;
  }();
  (void)installed;
}

}  // namespace

void catch_interruptions() {
  deferred = 1;
  install_handler();
}

int interrupted() {
  return received;
}

void stop_if_interrupted(const char* what) {
  if (received)
    throw std::runtime_error(std::string("interrupted (signal ") + std::to_string(received) +
                             ") during " + what + "; the earlier outputs are kept");
}

int register_temporary(const std::string& path) {
  install_handler();
  for (int i = 0; i < max_open; ++i)
    if (!in_use[i] && path.size() < sizeof open_temporaries[i]) {
      std::strcpy(open_temporaries[i], path.c_str());
      in_use[i] = 1;
      return i;
    }
  return -1;
}

void release_temporary(int slot) {
  if (slot >= 0) in_use[slot] = 0;
}

}  // namespace bumpwave
