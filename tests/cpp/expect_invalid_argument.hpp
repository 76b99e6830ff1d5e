#pragma once
// EXPECT_INVALID_ARGUMENT(statement, message): the statement throws std::invalid_argument whose
// what() is exactly `message` (the argument's name, the expected form and the value).

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#define EXPECT_INVALID_ARGUMENT(statement, message)                              \
  do {                                                                           \
    try {                                                                        \
      statement;                                                                 \
      ADD_FAILURE() << "no std::invalid_argument from " #statement;              \
    } catch (const std::invalid_argument& error_) {                              \
      EXPECT_EQ(std::string(error_.what()), std::string(message)) << #statement; \
    }                                                                            \
  } while (false)
