# Style.Layering: DESIGN.md's layer rule over the source tree (tests/style/layering.hpp). The
# order, leaves first, is the top-level UAVPLAN_LAYER_ORDER; UAVPLAN_LAYERS are the ones built.
uavplan_add_test(test_style SOURCES layering.cpp layering_test.cpp LIBS)
list(JOIN UAVPLAN_LAYER_ORDER "," uavplan_layer_order_csv)
list(JOIN UAVPLAN_LAYERS "," uavplan_layers_csv)
target_compile_definitions(test_style PRIVATE UAVPLAN_LAYER_ORDER="${uavplan_layer_order_csv}"
                           UAVPLAN_LAYERS="${uavplan_layers_csv}")
