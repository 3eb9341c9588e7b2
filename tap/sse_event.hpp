#pragma once
// Server-sent events (the text/event-stream format browsers read with EventSource): what
// helio-tap's page receives frames and status changes through.
#include <cstdint>
#include <string>

namespace helio {

// One event: "id: <id>\nevent: <name>\ndata: <line>\n...\n\n". Every line of `data`
// (split at \n, \r\n or \r) becomes its own data field, so the browser gets `data` back
// with \n between lines. Line breaks in `name` would end the field early; they are dropped.
std::string format_sse_event(const std::string& name, std::uint64_t id, const std::string& data);

// A comment line the browser ignores; sent to keep idle connections open and to notice
// clients that went away.
std::string format_sse_comment(const std::string& text);

// Tells the browser how long to wait before reconnecting after the stream breaks.
std::string format_sse_retry(unsigned milliseconds);

}  // namespace helio
