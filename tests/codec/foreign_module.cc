// A module from "another build": the right entry point, a table of another version.
#include "codec/module_abi.h"

extern "C" __attribute__((visibility("default"))) const SbCodecTable* sb_codec_table() {
  static const SbCodecTable table = [] {
    SbCodecTable t{};  // no functions: the front end must refuse it before calling one
    t.version = kSbCodecAbiVersion + 1;
    t.size = sizeof(SbCodecTable);
    return t;
  }();
  return &table;
}
