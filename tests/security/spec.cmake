# tests/security/spec.cmake: see security.cmake
