# cmake -DFILE=path -DMATCH=regex -P expect_file.cmake: fails unless the file exists and its text, with
# its lines joined by "/", matches the regular expression (a file a command wrote, checked for what it holds).
if(NOT EXISTS ${FILE})
  message(FATAL_ERROR "${FILE} was not written")
endif()
file(READ ${FILE} text)
string(REPLACE "\n" "/" text "${text}")
if(NOT text MATCHES "${MATCH}")
  message(FATAL_ERROR "${FILE} does not match ${MATCH}: ${text}")
endif()
