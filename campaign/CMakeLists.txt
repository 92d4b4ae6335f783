# Campaigns of dispersed flights (docs/campaigns.md): a library over the physics and the
# controller (no DDS: the runs are in-process flights on worker threads) and its program.
add_library(evtol_campaign_core key_path.cpp distribution.cpp campaign_spec.cpp run_documents.cpp run_setup.cpp
            flight_metrics.cpp campaign_run.cpp parallel_runs.cpp results_files.cpp)
target_include_directories(evtol_campaign_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
find_package(Threads REQUIRED)
target_link_libraries(evtol_campaign_core PUBLIC evtol_fcs sim_core Threads::Threads PRIVATE evtol_warnings)

# The report's PNGs and page come from tools/plots/campaign_report.py (python3-matplotlib).
add_executable(evtol_campaign apps/evtol_campaign.cpp ${PROJECT_SOURCE_DIR}/sim_core/apps/plot_python.cpp)
target_link_libraries(evtol_campaign PRIVATE evtol_campaign_core evtol_common evtol_warnings)
