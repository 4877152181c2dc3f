# Stands in for a tool the interop tests need and the configure did not find.
message(FATAL_ERROR "interop: ${WHAT} was not found when CMake configured; install it with "
                    "scripts/setup-deps (nodejs, npm, and node-mavlink via npm ci), then reconfigure")
