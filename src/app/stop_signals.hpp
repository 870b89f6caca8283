#pragma once
// SIGINT and SIGTERM (Ctrl-C, a batch system's time limit) ask a run to stop: the handler only
// records the signal, the time loop reads it once per step, finishes that step as its last (data
// files, a frame, a checkpoint when configured) and the command exits with ExitCode::stopped.
// A second signal ends the process at once, as without a handler. SIGXFSZ is ignored, so that a
// file-size limit turns into a failed write that is reported, not a silent kill.
namespace cloglb::app {

void install_stop_handlers();
// The signal received since install_stop_handlers() (0: none).
int stop_signal();
const char* signal_name(int signal);

}  // namespace cloglb::app
