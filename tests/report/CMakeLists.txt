sitfly_add_test(report SOURCES report_test.cpp DEPS sitfly_report)
