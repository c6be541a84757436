// src/core/ops/progress.h — progress reporting and cancelling of long operations.
#pragma once
#include <functional>

#include "core/util/errors.h"

namespace easytoy {

//! Called with the fraction done (0..1); returning false cancels the operation, which then leaves
//! its input as it was.
using ProgressCallback = std::function<bool(double)>;

//! Thrown by a command whose operation the user cancelled; the document is unchanged.
class OperationCancelled : public Error {
public:
    OperationCancelled() : Error("cancelled") {}
};

}  // namespace easytoy
