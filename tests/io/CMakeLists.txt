# The file readers and writers of sb::io.
set(SB_IO_TESTS ablation_io_test.cc vision_io_test.cc record_test.cc rules_io_test.cc scenario_io_test.cc
                 controller_io_test.cc yaml_util_test.cc pattern_io_test.cc
                 image_header_test.cc files_test.cc camera_io_test.cc)
# imgcodecs: image_header_test encodes its own inputs.
sb_add_test(io_test SOURCES ${SB_IO_TESTS} LIBS sb::io sb_vision_testing OpenCV::imgcodecs
  LABELS io)
