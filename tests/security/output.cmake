# tests/security/output.cmake: see security.cmake
