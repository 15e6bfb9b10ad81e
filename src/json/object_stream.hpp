#pragma once
// A JSON object read member by member, with one large array member taken element by element, so
// that a plan of 10,000 UAVs is never parsed (nor held, when read from a file) as one document
// (private to the io module).
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace tau4d::io {

/// Appends the next bytes of a text to its argument; false at the end.
using MoreText = std::function<bool(std::string&)>;

/// What stream_object() hands over: an element of the streamed array (its text, its index, and
/// the bytes readable from its start, for a parser's padding).
using OnElement =
    std::function<void(std::string_view text, std::size_t index, std::size_t readable)>;

/// Reads the top-level object of a text: the elements of its array member `key` go to
/// `on_element` one at a time, in order, and every other member is gathered, in order, into
/// `rest` (an object of them, where `key` stays as an empty array). The text is `whole`, or, when
/// `whole` is empty, what `more` gives.
///
/// Only the structure is scanned here; every piece is left to a full parser. Returns false when
/// the strict reader (parse_json()) must read the text instead: when it is not such an object, a
/// top-level key repeats or holds an escape, a byte is NUL, containers nest deeper than
/// `max_depth`, the structure is broken, or `key` is there but not an array. Then `rest` and
/// what was handed over mean nothing.
bool stream_object(std::string_view whole, const MoreText& more, std::string_view key,
                   const OnElement& on_element, std::string& rest, int max_depth = 64);

}  // namespace tau4d::io
