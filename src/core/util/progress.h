// src/core/util/progress.h — the one progress and cancel contract of every long operation.
//
// A long operation (validate, simplify, smooth, refine, merge, cut, flatten, suggest_seams,
// simulate, ...) takes its callback as the member `Progress progress` of its options struct. It
// calls it now and then with the fraction done (0..1; an estimate, which may dip); an empty one is never
// called. When the callback returns false the operation throws OperationCancelled and leaves its
// input as it was (there is no partial result). The callback is called on the thread that runs
// the operation.
#pragma once
#include <functional>

#include "core/util/errors.h"

namespace easytoy {

//! Called with the fraction done (0..1); returning false cancels the operation (OperationCancelled).
using Progress = std::function<bool(double)>;

//! Thrown by an operation, or a command, whose progress callback said stop; its input, or the
//! document, is unchanged.
class OperationCancelled : public Error {
public:
    OperationCancelled() : Error("cancelled") {}
};

}  // namespace easytoy
