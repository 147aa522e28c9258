// The search with the sampled backup, in a file of its own (ats/ats_search.h says why).
#include "ats/ats_search_of.h"

namespace hublab {

template std::unique_ptr<AtsSearch> make_search<planner::SampledBackup>(const HubPlanningModel&, const planner::PomcpowOptions&);
template double search_bytes<planner::SampledBackup>(const planner::TreeSize&, int, bool);

}  // namespace hublab
