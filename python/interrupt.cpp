#include "python/interrupt.hpp"

namespace osvp::python {
namespace {

std::atomic<bool> g_interrupted{false};
bool g_scope_active = false;  // main thread only

extern "C" void on_sigint(int) {
  g_interrupted.store(true);
}

bool in_main_thread() {
  namespace py = pybind11;
  const py::module_ threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

}  // namespace

SigintScope::SigintScope() {
  if (g_scope_active || !in_main_thread()) return;
  struct sigaction current {};
  if (sigaction(SIGINT, nullptr, &current) != 0 || current.sa_handler == SIG_IGN) return;
  struct sigaction action {};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  g_interrupted.store(false);
  if (sigaction(SIGINT, &action, &previous_) != 0) return;
  installed_ = true;
  g_scope_active = true;
  flag_ = &g_interrupted;
}

void SigintScope::finish() {
  if (!installed_) {
    if (interrupted()) throw Interrupted();
    return;
  }
  sigaction(SIGINT, &previous_, nullptr);
  installed_ = false;
  g_scope_active = false;
  if (!g_interrupted.load()) return;
  PyErr_SetInterrupt();
  if (PyErr_CheckSignals() != 0) throw pybind11::error_already_set();
  throw Interrupted();  // the user's handler did not raise: the call still did not finish
}

SigintScope::~SigintScope() {
  if (installed_) {
    sigaction(SIGINT, &previous_, nullptr);
    g_scope_active = false;
  }
}

}  // namespace osvp::python
