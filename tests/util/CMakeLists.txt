overcoat_add_test(test_util
  SOURCES streamed_json_test.cpp document_writer_test.cpp
  LIBS overcoat_util LABEL util)
