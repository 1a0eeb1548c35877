// shaderdbg entry point: holds the scene's inputs, runs the user's main, writes the capture.
void main() {
    _sdbg_begin();
$inputs
$entry
    _sdbg_user_main();
$exit
    _sdbg_end();
$finish
}
