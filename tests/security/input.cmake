# tests/security/input.cmake: see security.cmake
