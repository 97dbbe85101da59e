# One ctest per tst_*.qml
