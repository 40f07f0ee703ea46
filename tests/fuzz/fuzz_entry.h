// SPDX-License-Identifier: Apache-2.0
// The libFuzzer entry points every target in tests/fuzz defines, and replay_main.cpp calls.
#pragma once

#include <cstddef>
#include <cstdint>

/// Called once before the first input.
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv);
/// Runs one input; returns 0.
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
