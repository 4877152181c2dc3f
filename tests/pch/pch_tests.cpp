// The donor of the test binaries' precompiled header
// (cmake/precompiled_headers.cmake): it compiles the header once, and holds
// no code of its own.
