// yaml-cpp's node type, declared only: its header costs about a second of every compile that
// includes it, and the interfaces pass nodes by reference, so the files that read YAML include
// <yaml-cpp/yaml.h> themselves.
#pragma once

namespace YAML {
class Node;
}
