#include "runner/output_file.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace hublab::cli {

AtomicOutputFile::AtomicOutputFile(std::string path, const std::string& field)
    : path_(std::move(path)), kind_(check_output_file(path_, field)) {
  temp_path_ = kind_ == OutputKind::Stream ? path_ : path_ + ".tmp." + std::to_string(::getpid());
  out_.open(temp_path_, kind_ == OutputKind::Stream ? std::ios::binary | std::ios::out : std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write \"" + temp_path_ + "\"");
}

AtomicOutputFile::~AtomicOutputFile() {
  if (!committed_ && kind_ == OutputKind::Replace) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(temp_path_, ec);
  }
}

void AtomicOutputFile::commit() {
  out_.flush();
  if (!out_) throw std::runtime_error("writing \"" + temp_path_ + "\" failed");
  out_.close();
  if (kind_ == OutputKind::Replace) {
    std::error_code ec;
    std::filesystem::rename(temp_path_, path_, ec);
    if (ec) throw std::runtime_error("cannot move output into \"" + path_ + "\": " + ec.message());
  }
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  AtomicOutputFile f(path, path);
  f.stream() << text;
  f.commit();
}

}  // namespace hublab::cli
