tsun_add_style(mi_dot mi_dot.cpp)
