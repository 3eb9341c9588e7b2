#pragma once
// Writing the compositor's contact file (format and reader: proto/contact.hpp). Root writes it
// once its sockets are bound; it holds the session token, so it is created with mode 0600 and
// appears atomically (a reader never sees a half-written token).
#include <string>

#include "proto/contact.hpp"

namespace helio {

using proto::ContactInfo;
using proto::ContactReadResult;
using proto::format_contact;
using proto::parse_contact;
using proto::read_contact_file;

// Writes `path` atomically with mode 0600. Returns "" or a message naming the path and reason.
std::string write_contact_file(const std::string& path, const ContactInfo& info);

}  // namespace helio
