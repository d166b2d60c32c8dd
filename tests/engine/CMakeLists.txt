foreach(t collision flight_times event_tree random settle)
  tapsim_add_test(engine_${t} test_${t}.cpp LIBS tapsim_engine)
endforeach()
