// Writes the fuzzer's seed corpus: one file per sample message (proto/fuzz/sample_messages.hpp),
// encoded with the sample token. Run after a wire format change:
//   build/bin/proto_make_corpus proto/fuzz/corpus
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "proto/fuzz/sample_messages.hpp"

int main(int argc, char** argv) {
  using namespace helio::proto;
  if (argc != 2) {
    std::cerr << "usage: proto_make_corpus <corpus-folder>\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    std::cerr << "proto_make_corpus: cannot create " << dir << ": " << ec.message() << "\n";
    return 1;
  }
  for (const auto& [name, msg] : samples::all()) {
    const EncodeResult r = encode(msg, samples::token());
    if (!r.ok()) {
      std::cerr << "proto_make_corpus: sample " << name << " does not encode: " << r.error << "\n";
      return 1;
    }
    const auto path = dir / (name + ".bin");
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(r.bytes.data()), static_cast<std::streamsize>(r.bytes.size()));
    if (!out) {
      std::cerr << "proto_make_corpus: cannot write " << path << "\n";
      return 1;
    }
    std::cout << path.string() << ": " << r.bytes.size() << " bytes\n";
  }
  return 0;
}
