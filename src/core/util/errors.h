// src/core/util/errors.h — the exception hierarchy of EasyToy's core.
// Every failure that a user can cause is one of these, with a message that names what and where.
// The app shows what() next to the cursor; the CLI prints it and exits with status 2.
#pragma once
#include <stdexcept>
#include <string>

namespace easytoy {

//! Base of all EasyToy errors.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

//! The caller's data makes no sense: a bad recipe field, a stroke that is too short, a bad id.
class InvalidInput : public Error {
public:
    using Error::Error;
};

//! The geometry cannot be handled: open, non-manifold, self-intersecting, wrong placement.
class TopologyError : public Error {
public:
    using Error::Error;
};

//! A numerical method failed to converge or a factorisation failed.
class SolverError : public Error {
public:
    using Error::Error;
};

//! A file cannot be read or written, or its content is malformed.
class IoError : public Error {
public:
    using Error::Error;
};

//! An operation that a later issue brings; the message is "not implemented yet: OP".
class NotImplemented : public Error {
public:
    using Error::Error;
};

}  // namespace easytoy
