// SPDX-License-Identifier: MIT
// output.h: how samba-choreo answers: a refusal or failure as one line on standard error, a result
// as one line (or document) of JSON on standard output, and the check that a result holds no
// non-finite number before it is written.
//
// fail(code, message) writes "samba-choreo: <message>" (printable UTF-8, one line) to standard
// error and returns code: kBadInput (2) for bad input or usage, kFailure (1) for a failure.
// writeOutput(text) writes text and a newline to standard output: 0, or kFailure when it cannot.
#pragma once

#include "core/solver/samba.h"

#include <string>

namespace samba::cli {

constexpr int kBadInput = 2;
constexpr int kFailure = 1;

int fail(int code, const std::string& message);

int writeOutput(const std::string& text);

// Whether the error, the history and every coordinate of the frames are finite.
bool allFinite(const samba::Result& result);

}  // namespace samba::cli
