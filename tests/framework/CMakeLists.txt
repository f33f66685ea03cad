# tests/framework
