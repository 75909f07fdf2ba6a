// SPDX-License-Identifier: MIT
// main.cpp: the doctest main of the native test suites (samba_tests and samba_cli_tests).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
