ifl_add_module(NAME report
  SRCS labels.cc paper_tables.cc table_format.cc html_text.cc svg_charts.cc graph_svg.cc
       episode_html.cc store_index_html.cc
  MODULES core eval
  LIBS PkgConfig::GVC)
