# Fails when docs/PROTOCOL.md does not contain the output of smart_protocol_examples verbatim.
execute_process(COMMAND ${EXAMPLES} OUTPUT_VARIABLE generated RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "smart_protocol_examples failed (${rc})")
endif()
file(READ ${DOC} doc)
string(FIND "${doc}" "${generated}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${DOC} does not contain the current output of smart_protocol_examples: "
                      "regenerate its examples section")
endif()
