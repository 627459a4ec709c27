#pragma once
// A count with its noun for the messages the program prints: "1 thread", "2 threads", "0 snapshots".
#include <cstdint>
#include <string>
#include <string_view>

namespace gs::io {

// n followed by the singular for exactly one and the plural otherwise; the plural is the singular with
// an "s" unless given.
std::string counted(std::uint64_t n, std::string_view singular, std::string_view plural = {});

}  // namespace gs::io
