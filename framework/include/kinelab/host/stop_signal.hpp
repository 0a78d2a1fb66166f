#pragma once
/// \file
/// SIGINT / SIGTERM as a request to stop: the first signal sets a flag that stages read
/// through StageContext::stop_requested() and the runner checks between stages; a second
/// one removes the temporary files being written (pending_temp_files) and ends the process
/// at once with exit status 130. Nothing but async-signal-safe calls run in the handler.

namespace kinelab::host {

/// Exit status of a run ended by a signal (128 + SIGINT, as shells report it).
inline constexpr int kExitInterrupted = 130;

/// Installs the handlers for SIGINT and SIGTERM (idempotent).
void install_stop_handlers();
/// True once SIGINT or SIGTERM arrived (or request_stop() was called).
bool stop_requested();
/// The first signal that asked to stop (SIGINT, SIGTERM), 0 for request_stop() or none.
int stop_signal();
/// "SIGINT", "SIGTERM" or "a stop request".
const char* stop_signal_name();
/// Sets the flag as a signal would (for tests and callers that stop a run themselves).
void request_stop();
/// Clears the flag (a new run in the same process).
void clear_stop_request();

}  // namespace kinelab::host
