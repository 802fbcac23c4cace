tsun_add_style(axe_cut axe_cut.cpp)
