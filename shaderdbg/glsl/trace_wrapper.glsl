// shaderdbg entry point of a trace: holds the scene's inputs, records them, runs the user's main.
void main() {
    _sdbg_trace_begin();
$inputs
$entry
    _sdbg_user_main();
    _sdbg_trace_end();
}
