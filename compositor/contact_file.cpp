#include "compositor/contact_file.hpp"

#include "compositor/private_file.hpp"

namespace helio {

std::string write_contact_file(const std::string& path, const ContactInfo& info) {
  return write_private_file(path, format_contact(info));
}

}  // namespace helio
