# cpm_capture: reading pcap/pcapng captures (libpcap), taking ITS radio frames
# apart down to the BTP payload (Ethernet, Linux cooked, 802.11, radiotap,
# GeoNetworking, BTP, the TS 103 097 security envelope) and writing ITS frames
# and classic pcap files. Bytes only: it knows nothing of CPM content.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPCAP REQUIRED IMPORTED_TARGET libpcap)

cpm_add_library(capture EXPORT SOURCES
  src/capture_reader.cpp
  src/pcap_writer.cpp
  src/link.cpp
  src/ethernet.cpp
  src/ieee80211.cpp
  src/geonetworking.cpp
  src/btp.cpp
  src/security.cpp
  src/its_packet.cpp
  src/its_frame.cpp)
# libpcap stays private: the public headers do not include pcap.h.
target_link_libraries(cpm_capture PRIVATE PkgConfig::LIBPCAP)

if(CPM_BUILD_TESTS)
  add_executable(cpm_capture_tests
    test/layers_test.cpp
    test/security_test.cpp
    test/reader_writer_test.cpp
    test/tshark_test.cpp)
  target_link_libraries(cpm_capture_tests PRIVATE cpm_capture GTest::gtest GTest::gtest_main)
  target_include_directories(cpm_capture_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_compile_options(cpm_capture_tests PRIVATE -Wall -Wextra)
  include(GoogleTest)
  # Test names start with "capture." so that `ctest -R capture` selects them.
  gtest_discover_tests(cpm_capture_tests TEST_PREFIX "capture." DISCOVERY_TIMEOUT 60)
endif()
