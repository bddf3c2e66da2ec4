sitfly_add_test(campaign SOURCES campaign_test.cpp run_reader_test.cpp layout_test.cpp
  DEPS sitfly_campaign)
