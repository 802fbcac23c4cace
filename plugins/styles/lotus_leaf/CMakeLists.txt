tsun_add_style(lotus_leaf lotus_leaf.cpp)
