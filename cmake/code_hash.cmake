# Writes OUTPUT (a header defining AVS_CODE_VERSION "<version>+<hash>") where <hash> is the first
# 12 hex digits of the SHA-256 over the sources that determine a study's numbers (contract/,
# engine/, indices/, study/): the study stamps its results with it, and a rerun recomputes every case
# when the code changed. Rewritten only when the text changes, so unchanged code rebuilds nothing.
# Usage: cmake -DSOURCE_DIR=... -DOUTPUT=... -DVERSION=... -P code_hash.cmake
file(GLOB_RECURSE sources LIST_DIRECTORIES false
     ${SOURCE_DIR}/contract/*.cpp ${SOURCE_DIR}/contract/*.hpp
     ${SOURCE_DIR}/engine/*.cpp ${SOURCE_DIR}/engine/*.hpp
     ${SOURCE_DIR}/indices/*.cpp ${SOURCE_DIR}/indices/*.hpp
     ${SOURCE_DIR}/study/*.cpp ${SOURCE_DIR}/study/*.hpp)
list(SORT sources)
set(digests "")
foreach(source IN LISTS sources)
  file(SHA256 ${source} digest)
  file(RELATIVE_PATH name ${SOURCE_DIR} ${source})
  string(APPEND digests "${name}:${digest}\n")
endforeach()
string(SHA256 total "${digests}")
string(SUBSTRING ${total} 0 12 short)
set(text "#pragma once\n#define AVS_CODE_VERSION \"${VERSION}+${short}\"\n")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUTPUT} "${text}")
endif()
