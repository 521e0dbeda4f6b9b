# Runs convert.py into OUT and checks that it reproduces the committed files in SRC/generated.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${PYTHON} ${CONVERT} ${SRC}/model_int/model_int.onnx ${OUT} --input ${SRC}/model_int/input.txt
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "convert.py failed: ${rc}")
endif()
foreach(f dronet_weights.bin dronet_model.h input.pgm)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/${f} ${SRC}/generated/${f} RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "convert.py output ${f} differs from workloads/dronet/generated/${f}")
  endif()
endforeach()
