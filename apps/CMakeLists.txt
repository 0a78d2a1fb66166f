# The desktop tools. Each is its own executable `kinelab-<command>` beside `kinelab`, which
# runs it for `kinelab <command>` (framework/src/external_command.cpp).
# common/: the drawing surface both tools show their pictures on (VTK's Qt widget).
add_subdirectory(common)
add_subdirectory(digitize)
add_subdirectory(view)
