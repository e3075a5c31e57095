// The handler of every route of api/route_table.h: parse the Call, do the work, give the Reply.
// Bound to their routes by api/routes.cpp.
#pragma once

#include "api/route_call.h"

namespace reebdex {

Result<Reply> health(Call& call);
Result<Reply> ready(Call& call);
Result<Reply> metrics(Call& call);
Result<Reply> list_collections(Call& call);
Result<Reply> create_collection(Call& call);
Result<Reply> get_collection(Call& call);
Result<Reply> delete_collection(Call& call);
Result<Reply> web_page(Call& call);
Result<Reply> web_file(Call& call);
Result<Reply> snapshot(Call& call);
Result<Reply> list_models(Call& call);
Result<Reply> add_model(Call& call);
Result<Reply> put_model(Call& call);
Result<Reply> get_model(Call& call);
Result<Reply> delete_model(Call& call);
Result<Reply> get_model_mesh(Call& call);
Result<Reply> get_model_charts(Call& call);
Result<Reply> similar_models(Call& call);
Result<Reply> search(Call& call);
Result<Reply> signatures(Call& call);

}  // namespace reebdex
